#include "atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>

namespace texmap::report {

namespace fs = std::filesystem;

namespace {

std::string temporaryName(const std::string& path) {
    std::random_device random;
    return path + "." + std::to_string(getpid()) + "-" + std::to_string(random()) + ".tmp";
}

// write(2) may write less than asked; loop until all of it is out.
bool writeAll(int fd, const std::string& bytes) {
    size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += size_t(n);
    }
    return true;
}

}  // namespace

Status writeFileAtomically(const std::string& path, const std::string& bytes) {
    std::error_code ec;
    if (fs::path(path).has_parent_path()) fs::create_directories(fs::path(path).parent_path(), ec);
    const std::string temporary = temporaryName(path);
    const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0) return makeError("cannot create " + temporary + ": " + std::strerror(errno));
    // fsync before the rename: without it a power cut after the rename can leave the final name
    // on an empty or short file (ext4 and XFS may write the rename before the data).
    const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
    const int error = errno;
    ::close(fd);
    if (!written) {
        fs::remove(temporary, ec);
        return makeError("cannot write " + temporary + ": " + std::strerror(error));
    }
    fs::rename(temporary, path, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        return makeError("cannot rename " + temporary + " to " + path + ": " + ec.message());
    }
    return Ok{};
}

}  // namespace texmap::report
