#pragma once
/// file_fingerprint: the identity of an input file or folder by content, for journals
/// (journal.h): a replay must load the same scenario, fleet, nav data and BADA files as the run,
/// wherever they are on the replaying machine.
///
/// "fnv1a64:<16 hex digits>:<files>": FNV-1a 64 over every regular file under the path (the
/// path itself when it is a file, then by content only), in sorted order of relative path, each
/// as its relative path, a NUL, its size and its bytes. "none" for an empty path. Throws
/// tgf::Error naming the path when it does not exist or cannot be read. Tested in
/// tests/server/journal_test.cpp.

#include <filesystem>
#include <string>

namespace tgf::server {

std::string file_fingerprint(const std::filesystem::path& path);

}  // namespace tgf::server
