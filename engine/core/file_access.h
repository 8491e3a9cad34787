// Why a path given as an input file cannot be read: one answer for every place that opens a file
// by name (scenes, meshes, glTF models and their buffers, textures, environment panoramas, bump
// maps, images to compare), so that a directory is never reported as a missing file.
// docs/input-rules.md, "Paths".
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace texmap {

// nullopt when `path` names a regular file (after symbolic links) that this process can open for
// reading; otherwise the reason, one of
//   "file not found"            nothing at that path (or a dangling link)
//   "is a directory"
//   "is not a regular file"     a device, FIFO or socket
//   "is not readable: <why>"    it exists but opening it failed (permissions, mostly)
// Never throws (the throwing std::filesystem overloads fail on, e.g., a name too long).
std::optional<std::string> unreadableFileReason(const std::filesystem::path& path);

}  // namespace texmap
