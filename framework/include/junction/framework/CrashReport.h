#pragma once
// Names what the process was doing when a fatal signal kills it: a plugin is trusted code in the
// host's address space (docs/reliability.md), so a plugin that segfaults or aborts takes the process
// down; the handler prints one line naming the plugin being loaded or the run in progress, then
// re-raises the signal so that the exit status stays the signal's.

#include <string>

namespace junction
{
    /** Installs the handler for SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT (once; later calls do
        nothing). On one of them it writes "junction: fatal signal 11 (Segmentation fault) while WHAT"
        to stderr, WHAT the innermost CrashScope of the signalled thread ("while running" when none),
        restores the default action and re-raises. */
    void installCrashHandler();

    /** The name of a signal for messages: "Segmentation fault", "Aborted", ... */
    std::string signalName(int signal);

    /** While alive, names what the calling thread does ("loading plugin 'libbad.so'") in the
        handler's message; scopes nest. */
    class CrashScope
    {
    public:
        explicit CrashScope(const std::string &what);
        ~CrashScope();
        CrashScope(const CrashScope &) = delete;
        CrashScope &operator=(const CrashScope &) = delete;

    private:
        std::string previous_;
    };
} // namespace junction
