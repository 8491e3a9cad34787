// Files that are either whole or absent: written under a temporary name of this writer's own in
// the same folder, flushed to the disk, then renamed over the final name. rename(2) replaces the
// name atomically (POSIX), so a reader sees the old file or the new one, never part of one, and a
// process killed part way leaves only its temporary file (NAME.*.tmp), which no reader opens.
#pragma once

#include <string>

#include "core/result.h"

namespace texmap::report {

// Writes `bytes` to `path` as above, creating the parent folders. The temporary name carries the
// writer's process id and a random number: shards of a job array that share a folder (the
// reference cache) may write the same name at once, and a shared temporary name would
// interleave their bytes or let one rename the other's file away.
Status writeFileAtomically(const std::string& path, const std::string& bytes);

}  // namespace texmap::report
