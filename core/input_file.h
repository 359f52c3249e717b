#pragma once
/// read_input_file(): the one way every loader reads a whole input file (scenario, server
/// config, fleet, nav data, BADA, DIS entity types, type stand-ins). Only a regular file is
/// read (a device such as /dev/zero, a FIFO or a directory is refused before any byte is read)
/// and at most `max_bytes`: a larger file, or one that grows past it while read, is refused
/// with its size. Errors throw tgf::Error "PATH: WHAT: reason".
/// Tested in tests/core/input_file_test.cpp.

#include <cstdint>
#include <string>
#include <string_view>

namespace tgf {

/// The documented maximum of an input file: 16 MiB [PROPOSED]. The largest shipped input is
/// 5 kB (config/navdata/new_york.yaml); a BADA 3 OPF file is about 6 kB; a nav data file of
/// every fix of a large TRACON is well under 1 MB. nginx caps a request body at 1 MB by
/// default; 16 MiB leaves room for a whole FAA CIFP extract in one file.
inline constexpr std::uintmax_t kMaxInputFileBytes = 16u * 1024u * 1024u;

/// The contents of the regular file `path`; `what` names the kind of file in errors
/// ("scenario file", "server config").
std::string read_input_file(const std::string& path, std::string_view what,
                            std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace tgf
