#pragma once
// Runs the built junction binary: in a shell, capturing exit code, stdout and stderr; or spawned in
// the background (for tests that kill it mid-run).

#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char **environ;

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

    /** Starts `args[0]` with the rest as its arguments (no shell), stdout to /dev/null, stderr to
        `errPath` (by default /dev/null); returns its pid. */
    inline pid_t spawnProgram(std::vector<std::string> args, const std::string &errPath = "/dev/null")
    {
        std::vector<char *> argv;
        for (auto &a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        pid_t pid = 0;
        const int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0)
            throw std::runtime_error("cannot spawn " + args[0]);
        return pid;
    }

    /** Starts junction with `args` (no shell), as spawnProgram. */
    inline pid_t spawnJunction(std::vector<std::string> args, const std::string &errPath = "/dev/null")
    {
        args.insert(args.begin(), std::string(JUNCTION_BINARY_DIR) + "/cli/junction");
        return spawnProgram(std::move(args), errPath);
    }

    /** Waits for the process: its exit code, or minus the signal that ended it. */
    inline int waitExit(pid_t pid)
    {
        int status = 0;
        if (::waitpid(pid, &status, 0) != pid)
            throw std::runtime_error("waitpid failed");
        return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    }

    /** An empty folder <build>/test-output/<name> for a test's files, made anew on every call. */
    inline std::string scratchFolder(const std::string &name)
    {
        const std::string dir = std::string(JUNCTION_BINARY_DIR) + "/test-output/" + name;
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir;
    }

    /** The lines of a file (none when it is missing). */
    inline std::vector<std::string> fileLines(const std::string &path)
    {
        std::ifstream in(path);
        std::vector<std::string> out;
        for (std::string line; std::getline(in, line);)
            out.push_back(line);
        return out;
    }
} // namespace junction::test
