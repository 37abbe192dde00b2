// AtomicFile: replace a file's contents all at once, so that a crash or a full disk never leaves
// a half-written file behind: write a temporary file beside the target, flush it to disk, then
// rename it over the target.
#ifndef tfd_AtomicFile_h
#define tfd_AtomicFile_h

#include <string>

namespace tfd
{

/// Writes content to path atomically. Throws tfd::Error naming the path and the system's reason.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// For writers that open files themselves (VTK's): a fresh, unique path in the target's
/// directory to write to, then CommitTemporaryFile to move it over the target, or
/// DiscardTemporaryFile on failure.
std::string TemporaryPathFor(const std::string& path);
void CommitTemporaryFile(const std::string& temporary, const std::string& path);
void DiscardTemporaryFile(const std::string& temporary);

/// Reads a whole file; throws tfd::Error naming the path when it cannot.
std::string ReadFile(const std::string& path);

} // namespace tfd

#endif
