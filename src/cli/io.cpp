// io.cpp — see io.hpp.
#include "io.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>


namespace tl::cli {

Result<std::string> read_input_file(const std::string& path, std::uintmax_t max_bytes) {
    // open first, then fstat the descriptor (no race between the check and the read); O_NONBLOCK so that
    // opening a FIFO without a writer does not hang (it is refused as "not a regular file" below)
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return Result<std::string>::fail(Errc::NotFound, std::string("cannot open: ") + std::strerror(errno));
    struct Closer { int fd; ~Closer() { ::close(fd); } } closer{fd};
    struct stat st{};
    if (::fstat(fd, &st) != 0) return Result<std::string>::fail(std::string("cannot read: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) return Result<std::string>::fail("is a folder, not a file");
    if (!S_ISREG(st.st_mode))
        return Result<std::string>::fail("not a regular file (a device, pipe or socket): give a file");
    const std::string limit = std::to_string(max_bytes >> 20) + " MiB";
    if (std::uintmax_t(st.st_size) > max_bytes)
        return Result<std::string>::fail(Errc::Budget, std::to_string(st.st_size) + " bytes, more than the " + limit +
                                                           " an input file may have");
    std::string text;
    text.reserve(size_t(st.st_size));
    char buf[65536];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0) {
            if (errno == EINTR) continue;
            return Result<std::string>::fail(std::string("cannot read: ") + std::strerror(errno));
        }
        if (n == 0) break;
        if (text.size() + size_t(n) > max_bytes)   // it grew while being read
            return Result<std::string>::fail(Errc::Budget, "more than the " + limit + " an input file may have (it grew while being read)");
        text.append(buf, size_t(n));
    }
    return text;
}

bool flush_stdout() {
    errno = 0;
    std::cout.flush();   // synced with stdio: this is fflush(stdout), which sets errno when it fails
    const bool cpp_ok = bool(std::cout);
    int e = errno;
    errno = 0;
    const bool c_ok = std::fflush(stdout) == 0 && !std::ferror(stdout);
    if (cpp_ok && c_ok) return true;
    if (e == 0) e = errno;
    if (e == 0) {   // the write failed earlier and its errno is gone: the output is lost already, ask once more
        std::clearerr(stdout);
        errno = 0;
        if (std::fputc('\n', stdout) == EOF || std::fflush(stdout) != 0) e = errno;
    }
    std::cerr << "error: cannot write to standard output" << (e ? std::string(": ") + std::strerror(e) : std::string())
              << "\n";
    return false;
}

}  // namespace tl::cli
