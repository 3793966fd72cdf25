#include "junction/framework/AtomicFile.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace junction
{
    namespace
    {
        std::runtime_error ioError(const std::string &what, const std::string &path)
        {
            return std::runtime_error(what + " '" + path + "': " + std::strerror(errno));
        }

        void writeAll(int fd, std::string_view content, const std::string &path)
        {
            while (!content.empty())
            {
                const ssize_t n = ::write(fd, content.data(), content.size());
                if (n < 0)
                {
                    if (errno == EINTR)
                        continue;
                    throw ioError("cannot write", path);
                }
                content.remove_prefix(static_cast<std::size_t>(n));
            }
        }

        void ensureParent(const std::string &path)
        {
            const auto parent = std::filesystem::path(path).parent_path();
            if (!parent.empty())
                std::filesystem::create_directories(parent);
        }
    } // namespace

    void writeFileAtomically(const std::string &path, std::string_view content)
    {
        ensureParent(path);
        std::string tmp = path + ".tmp.XXXXXX";
        const int fd = ::mkstemp(tmp.data());
        if (fd < 0)
            throw ioError("cannot create a temporary file for", path);
        try
        {
            writeAll(fd, content, path);
            if (::fsync(fd) != 0)
                throw ioError("cannot flush", path);
        }
        catch (...)
        {
            ::close(fd);
            ::unlink(tmp.c_str());
            throw;
        }
        ::fchmod(fd, 0644);
        ::close(fd);
        if (::rename(tmp.c_str(), path.c_str()) != 0)
        {
            const auto error = ioError("cannot replace", path);
            ::unlink(tmp.c_str());
            throw error;
        }
    }

    void appendLineDurably(const std::string &path, std::string_view line)
    {
        ensureParent(path);
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd < 0)
            throw ioError("cannot open", path);
        std::string text(line);
        text += '\n';
        try
        {
            writeAll(fd, text, path);
            if (::fsync(fd) != 0)
                throw ioError("cannot flush", path);
        }
        catch (...)
        {
            ::close(fd);
            throw;
        }
        ::close(fd);
    }

    std::string readFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
        std::ostringstream out;
        out << in.rdbuf();
        return out.str();
    }
} // namespace junction
