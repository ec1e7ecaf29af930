// SPDX-License-Identifier: BSD-3-Clause
// The bench's child processes: starting one in its own process group, and stopping them (private to src/bench).
#pragma once

#include <string>
#include <vector>

#include <sys/types.h>

namespace twinmcs
{
    /**
     * Starts `args` (args[0] the executable's path) as a child process in a process group of its own (its
     * pid), so that a terminal's Ctrl-C reaches the bench and not the child, and signalChild() reaches the
     * child's own children too. Its standard input is /dev/null, its standard output and error go to `logPath`
     * (created or truncated), SIGINT and SIGTERM have their default action in it, and it is killed (SIGKILL)
     * if the thread that started it ends before reaping it (PR_SET_PDEATHSIG), so that a bench killed outright
     * leaves no orphan planning on. `memoryLimitMb` > 0 sets its address-space limit (RLIMIT_AS), MB, or under
     * AddressSanitizer its resident-memory limit (ASAN_OPTIONS hard_rss_limit_mb).
     * @return the child's pid (and process group id).
     * @throws ompl::Exception if the log or /dev/null cannot be opened or fork() fails.
     */
    pid_t spawnChild(const std::vector<std::string> &args, const std::string &logPath, double memoryLimitMb);

    /** Sends `signal` to the process group of the child `pid` (to the child alone if it has no group yet). */
    void signalChild(pid_t pid, int signal);

    /**
     * Stops the running children `pids`: SIGTERM to each one's process group, up to `graceSeconds` s (finite,
     * >= 0) for them to end, then SIGKILL to the groups of those still there, and reaps every one of them (no
     * zombie is left); a last SIGKILL to each group ends any of their own children that outlived them.
     */
    void stopChildren(const std::vector<pid_t> &pids, double graceSeconds);
}  // namespace twinmcs
