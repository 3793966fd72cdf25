#pragma once
// Runs the built junction binary in a shell and captures exit code, stdout and stderr.

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace junction::test
{
    struct CommandResult
    {
        int exitCode = -1;
        std::string out;
        std::string err;
    };

    inline std::string slurp(const std::string &path)
    {
        std::ifstream in(path);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** args are appended to the junction binary verbatim (shell syntax). */
    inline CommandResult runJunction(const std::string &args)
    {
        static int counter = 0;
        const std::string base = std::string(JUNCTION_BINARY_DIR) + "/tests/cli-run-" + std::to_string(::getpid()) +
                                 "-" + std::to_string(counter++);
        const std::string cmd =
            std::string(JUNCTION_BINARY_DIR) + "/cli/junction " + args + " >" + base + ".out 2>" + base + ".err";
        CommandResult r;
        const int status = std::system(cmd.c_str());
        r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        r.out = slurp(base + ".out");
        r.err = slurp(base + ".err");
        std::remove((base + ".out").c_str());
        std::remove((base + ".err").c_str());
        return r;
    }
} // namespace junction::test
