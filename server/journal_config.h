#pragma once
/// What of a server configuration a journal records (journal.h), and the check of a replay's
/// configuration against it.
///
/// Recorded: every setting of the table (server_settings.h) except the run-local ones, which
/// change neither the state nor the bytes of the DIS PDUs: threads, pacing (fast-time,
/// duration, max_lag_s), where the output goes (dis.destination, broadcast, multicast),
/// exercise-control input (dis.listen_*), the control socket (control.*), logging.*, trace.*,
/// the shared clock (start-at, join: the journal keeps the paced clock itself) and the journal flags
/// themselves. Paths are recorded absolute, and each input file or folder
/// also by content (file_fingerprint.h): a replay may find them elsewhere, not changed.

#include <set>
#include <string>
#include <vector>

#include "server/journal.h"
#include "server/server_config.h"
#include "server/server_settings.h"

namespace tgf::server {

/// The key a journal names a setting by: its YAML path, else its flag without "--".
std::string journal_key(const Setting& s);
/// Whether a setting is run-local (not recorded, free in a replay).
bool journal_run_local(const Setting& s);

/// The header of a journal for this configuration: the recorded settings, the inputs and their
/// fingerprints (throws tgf::Error when an input cannot be read), the clock.
JournalHeader journal_header(const ServerConfig& config);

/// Applies a journal's recorded settings to `config` (the replay runs with the journal's
/// configuration). Returns what cannot be taken: a setting this server does not know.
std::vector<std::string> adopt_journal_settings(const JournalHeader& journal, ServerConfig& config);

/// What differs between a journal's header and the replay's: a recorded setting with another
/// value (the command line overrode it; paths are compared by content instead), a setting not
/// in the journal, an input with other content. Empty when the replay matches. Each entry is
/// one line naming the setting or input, the journal's line, its value and this run's.
std::vector<std::string> journal_differences(const Journal& journal, const JournalHeader& replay);

}  // namespace tgf::server
