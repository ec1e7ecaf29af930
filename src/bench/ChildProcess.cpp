// SPDX-License-Identifier: BSD-3-Clause
#include "ChildProcess.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

// The process environment (POSIX), copied for the children.
extern char **environ;

namespace twinmcs
{
    namespace
    {
        constexpr int kExecFailed = 127;
        constexpr double kLargestMemoryLimitMb = 1099511627776.0;  // 2^40 MB
        // How often stopChildren() looks whether the children have ended.
        constexpr long kStopPollNanoseconds = 10'000'000;

        // Whether this build runs under AddressSanitizer (GCC and clang predefine __SANITIZE_ADDRESS__; older
        // clang only answers __has_feature): its children, the same executable, are then sanitized too.
#if defined(__SANITIZE_ADDRESS__)
        constexpr bool kAddressSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
        constexpr bool kAddressSanitized = true;
#else
        constexpr bool kAddressSanitized = false;
#endif
#else
        constexpr bool kAddressSanitized = false;
#endif

        // Blocks SIGINT and SIGTERM for its lifetime, so that neither runs the bench's handler in a child between
        // fork() and the child's reset of them.
        class BlockedStopSignals
        {
        public:
            BlockedStopSignals()
            {
                sigemptyset(&blocked_);
                sigaddset(&blocked_, SIGINT);
                sigaddset(&blocked_, SIGTERM);
                ::pthread_sigmask(SIG_BLOCK, &blocked_, &previous_);
            }
            ~BlockedStopSignals() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
            BlockedStopSignals(const BlockedStopSignals &) = delete;
            BlockedStopSignals &operator=(const BlockedStopSignals &) = delete;

            const sigset_t &previous() const { return previous_; }

        private:
            sigset_t blocked_{};
            sigset_t previous_{};
        };
    }  // namespace

    pid_t spawnChild(const std::vector<std::string> &args, const std::string &logPath, double memoryLimitMb)
    {
        const int log = ::open(logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
        if (log < 0)
            throw ompl::Exception("BenchRunner", "cannot create " + logPath + ": " + std::strerror(errno));
        const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
        if (null < 0)
        {
            const int error = errno;
            ::close(log);
            throw ompl::Exception("BenchRunner", std::string("cannot open /dev/null: ") + std::strerror(error));
        }
        std::vector<char *> argv;
        for (const std::string &arg : args)
            argv.push_back(const_cast<char *>(arg.c_str()));
        argv.push_back(nullptr);
        // Limits beyond 2^40 MB (a petabyte) are as good as none; clamping keeps the conversions defined.
        const double limitMb = std::min(memoryLimitMb, kLargestMemoryLimitMb);
        rlimit limit{};
        limit.rlim_cur = limit.rlim_max = static_cast<rlim_t>(limitMb * 1024.0 * 1024.0);
        const bool addressLimit = limitMb > 0.0 && !kAddressSanitized;
        // A sanitized child cannot start under an address-space limit (AddressSanitizer reserves terabytes
        // of address space for its shadow memory): it gets the sanitizer's own resident-memory limit.
        std::vector<std::string> environment;
        const bool rssLimit = limitMb > 0.0 && kAddressSanitized;
        for (char **entry = environ; *entry != nullptr; ++entry)
            if (!rssLimit || std::strncmp(*entry, "ASAN_OPTIONS=", 13) != 0)
                environment.emplace_back(*entry);
        if (rssLimit)
        {
            const char *options = std::getenv("ASAN_OPTIONS");
            std::string asan = "ASAN_OPTIONS=";
            if (options != nullptr && *options != '\0')
                asan += std::string(options) + ":";
            asan += "hard_rss_limit_mb=" + std::to_string(static_cast<long long>(std::ceil(limitMb)));
            environment.push_back(asan);
        }
        std::vector<char *> envp;
        for (const std::string &entry : environment)
            envp.push_back(const_cast<char *>(entry.c_str()));
        envp.push_back(nullptr);

        struct sigaction defaultAction{};
        defaultAction.sa_handler = SIG_DFL;
        sigemptyset(&defaultAction.sa_mask);
        const pid_t parent = ::getpid();
        pid_t pid = -1;
        int error = 0;
        {
            const BlockedStopSignals blocked;
            pid = ::fork();
            if (pid == 0)
            {
                // The child: only async-signal-safe calls until execve.
                ::setpgid(0, 0);
                ::sigaction(SIGINT, &defaultAction, nullptr);
                ::sigaction(SIGTERM, &defaultAction, nullptr);
                ::sigprocmask(SIG_SETMASK, &blocked.previous(), nullptr);
                ::prctl(PR_SET_PDEATHSIG, SIGKILL);
                if (::getppid() != parent)
                    ::_exit(kExecFailed);
                ::dup2(null, STDIN_FILENO);
                ::dup2(log, STDOUT_FILENO);
                ::dup2(log, STDERR_FILENO);
                if (addressLimit)
                    ::setrlimit(RLIMIT_AS, &limit);
                ::execve(argv[0], argv.data(), envp.data());
                const char message[] = "twinmcs bench: cannot execute the planner process\n";
                const ssize_t ignored = ::write(STDERR_FILENO, message, sizeof message - 1);
                (void)ignored;
                ::_exit(kExecFailed);
            }
            error = errno;
            // Both sides set the group, so that it exists as soon as fork() returns here (signalChild needs it).
            if (pid > 0)
                ::setpgid(pid, pid);
        }
        ::close(log);
        ::close(null);
        if (pid < 0)
            throw ompl::Exception("BenchRunner", std::string("cannot start a child process: ") + std::strerror(error));
        return pid;
    }

    void signalChild(pid_t pid, int signal)
    {
        if (::kill(-pid, signal) != 0)
            ::kill(pid, signal);
    }

    void stopChildren(const std::vector<pid_t> &pids, double graceSeconds)
    {
        using Clock = std::chrono::steady_clock;
        for (const pid_t pid : pids)
            signalChild(pid, SIGTERM);
        std::vector<pid_t> left = pids;
        const auto giveUp = Clock::now() + std::chrono::duration<double>(std::max(0.0, graceSeconds));
        while (!left.empty())
        {
            for (auto it = left.begin(); it != left.end();)
            {
                int status = 0;
                const pid_t done = ::waitpid(*it, &status, WNOHANG);
                it = done == *it || (done < 0 && errno == ECHILD) ? left.erase(it) : it + 1;
            }
            if (left.empty() || Clock::now() >= giveUp)
                break;
            const timespec pause{0, kStopPollNanoseconds};
            ::nanosleep(&pause, nullptr);
        }
        for (const pid_t pid : left)
        {
            signalChild(pid, SIGKILL);
            int status = 0;
            while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
                continue;
        }
        // A group outlives its leader while any of its members runs; none may plan on.
        for (const pid_t pid : pids)
            ::kill(-pid, SIGKILL);
    }
}  // namespace twinmcs
