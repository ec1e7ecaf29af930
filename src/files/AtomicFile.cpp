// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/files/AtomicFile.h>

#include <ompl/util/Exception.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace twinmcs
{
    namespace
    {
        // Writes all of `bytes` to `fd`; false (with errno set) on failure.
        bool writeAll(int fd, const std::string &bytes)
        {
            const char *data = bytes.data();
            std::size_t left = bytes.size();
            while (left > 0)
            {
                const ssize_t written = ::write(fd, data, left);
                if (written < 0)
                {
                    if (errno == EINTR)
                        continue;
                    return false;
                }
                data += written;
                left -= static_cast<std::size_t>(written);
            }
            return true;
        }

        // An error about `path`, prefixed by `who` unless that is empty.
        ompl::Exception failure(const std::string &who, const std::string &message)
        {
            return who.empty() ? ompl::Exception(message) : ompl::Exception(who, message);
        }
    }  // namespace

    void writeFileAtomically(const std::string &path, const std::string &bytes, const std::string &who)
    {
        const std::size_t slash = path.rfind('/');
        const std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
        const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
        if (base.empty())
            throw failure(who, path + ": not a file name");

        static std::atomic<unsigned> counter{0};
        std::string temp;
        int fd = -1;
        for (int attempt = 0; attempt < 100 && fd < 0; ++attempt)
        {
            temp = dir + "." + base + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
            fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
            if (fd < 0 && errno != EEXIST)
                break;
        }
        if (fd < 0)
            throw failure(who, path + ": cannot create a temporary file: " + std::strerror(errno));

        const bool written = writeAll(fd, bytes) && ::fsync(fd) == 0;
        const int writeErrno = errno;
        const bool closed = ::close(fd) == 0;
        if (!written || !closed)
        {
            const int error = written ? errno : writeErrno;
            ::unlink(temp.c_str());
            throw failure(who, path + ": cannot write: " + std::strerror(error));
        }
        if (const char *fault = std::getenv("TWINMCS_FAULT_BEFORE_RENAME"); fault != nullptr && base == fault)
            ::raise(SIGKILL);
        if (::rename(temp.c_str(), path.c_str()) != 0)
        {
            const int error = errno;
            ::unlink(temp.c_str());
            throw failure(who, path + ": cannot rename the temporary file into place: " +
                                           std::strerror(error));
        }
    }
}  // namespace twinmcs
