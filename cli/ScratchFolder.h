#pragma once
// A temporary folder for a bench's run records when --results is not given, removed with them.

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace junction::cli
{
    /** A folder for the records when --results is not given, removed with its records at the end. */
    class ScratchFolder
    {
    public:
        ScratchFolder()
        {
            std::string pattern = (std::filesystem::temp_directory_path() / "junction-bench-XXXXXX").string();
            if (::mkdtemp(pattern.data()) == nullptr)
                throw std::runtime_error("cannot create a temporary folder for the bench records");
            path_ = pattern;
        }
        ~ScratchFolder()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        ScratchFolder(const ScratchFolder &) = delete;
        ScratchFolder &operator=(const ScratchFolder &) = delete;
        const std::string &path() const
        {
            return path_;
        }

    private:
        std::string path_;
    };
} // namespace junction::cli
