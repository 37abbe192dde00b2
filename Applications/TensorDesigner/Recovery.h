// Recovery: where the journals of running sessions live, and finding the one a killed session
// left. Each running tfd-designer writes DIR/session-PID.json as it goes and removes it when it
// closes; a journal whose process is gone is a session that did not close, offered at the next
// start.
#ifndef tfd_designer_Recovery_h
#define tfd_designer_Recovery_h

#include <string>

namespace tfddesigner
{

/// The directory of session journals: `dir` if not empty, else $TFD_DESIGNER_SESSION_DIR, else
/// the user's application data directory (…/tfd-designer/sessions). Created if missing; throws
/// tfd::Error when it cannot be.
std::string SessionDirectory(const std::string& dir);

/// This process's journal in directory.
std::string JournalPathFor(const std::string& directory);

/// The newest journal in directory whose session is no longer running (empty: none).
std::string FindAbandonedJournal(const std::string& directory);

/// Moves an abandoned journal aside (….recovered or ….declined), so it is offered only once.
void SetAside(const std::string& journal, const std::string& why);

} // namespace tfddesigner

#endif
