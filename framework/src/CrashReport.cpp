#include "junction/framework/CrashReport.h"

#include <algorithm>
#include <csignal>
#include <cstring>
#include <mutex>
#include <unistd.h>

namespace junction
{
    namespace
    {
        constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

        /** The thread's current scope text, NUL-terminated: a fixed buffer, so that the handler reads
            it without allocating (synchronous signals arrive on the thread that caused them). */
        struct ScopeText
        {
            char text[512] = {};
        };
        thread_local ScopeText scope;

        void writeAll(const char *s)
        {
            std::size_t left = std::strlen(s);
            while (left > 0)
            {
                const ssize_t n = ::write(STDERR_FILENO, s, left);
                if (n <= 0)
                    return;
                s += n;
                left -= static_cast<std::size_t>(n);
            }
        }

        void onFatalSignal(int signal)
        {
            char number[16];
            int n = signal, k = 0;
            char digits[16];
            do
                digits[k++] = static_cast<char>('0' + n % 10);
            while ((n /= 10) > 0 && k < 15);
            for (int i = 0; i < k; ++i)
                number[i] = digits[k - 1 - i];
            number[k] = '\0';
            // One write of the whole line: a progress line written by another thread at the same
            // moment then cannot land in the middle of it.
            char line[1024];
            std::size_t used = 0;
            for (const char *part : {"junction: fatal signal ", static_cast<const char *>(number), " (",
                                     static_cast<const char *>(strsignal(signal)), ") while ",
                                     static_cast<const char *>(scope.text[0] != '\0' ? scope.text : "running"), "\n"})
                for (; *part != '\0' && used + 1 < sizeof line; ++part)
                    line[used++] = *part;
            line[used] = '\0';
            writeAll(line); // strsignal: glibc's table of constant strings
            std::signal(signal, SIG_DFL);
            std::raise(signal);
        }

        void setScope(const std::string &text)
        {
            const std::size_t n = std::min(text.size(), sizeof(scope.text) - 1);
            std::memcpy(scope.text, text.data(), n);
            scope.text[n] = '\0';
        }
    } // namespace

    void installCrashHandler()
    {
        static std::once_flag once;
        std::call_once(once,
                       []
                       {
                           struct sigaction action = {};
                           action.sa_handler = onFatalSignal;
                           sigemptyset(&action.sa_mask);
                           action.sa_flags = SA_RESETHAND | SA_NODEFER;
                           for (int s : kSignals)
                               ::sigaction(s, &action, nullptr);
                       });
    }

    std::string signalName(int signal)
    {
        const char *name = strsignal(signal);
        return name != nullptr ? name : "signal " + std::to_string(signal);
    }

    CrashScope::CrashScope(const std::string &what)
      : previous_(scope.text)
    {
        setScope(what);
    }

    CrashScope::~CrashScope()
    {
        setScope(previous_);
    }
} // namespace junction
