#include "file_access.h"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace texmap {

namespace fs = std::filesystem;

std::optional<std::string> unreadableFileReason(const fs::path& path) {
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);  // follows symbolic links
    if (status.type() == fs::file_type::not_found) return std::string("file not found");
    if (ec) return "is not readable: " + ec.message();  // e.g. a folder on the way not searchable
    if (status.type() == fs::file_type::directory) return std::string("is a directory");
    if (status.type() != fs::file_type::regular) return std::string("is not a regular file");
    errno = 0;
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        const int error = errno;
        return "is not readable: " + std::string(error ? std::strerror(error) : "cannot open");
    }
    return std::nullopt;
}

}  // namespace texmap
