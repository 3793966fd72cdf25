#include "junction/framework/PngExport.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace junction
{
    bool writePngBeside(const std::string &svgPath, double zoom)
    {
        const std::filesystem::path svg(svgPath);
        const std::filesystem::path png = std::filesystem::path(svg).replace_extension(".png");
        const std::string temporary = png.string() + ".tmp" + std::to_string(::getpid());
        const std::string zoomText = std::to_string(zoom);
        const pid_t pid = ::fork();
        if (pid < 0)
            throw std::runtime_error(svgPath + ": cannot start rsvg-convert: fork failed");
        if (pid == 0)
        {
            ::execlp("rsvg-convert", "rsvg-convert", "--zoom", zoomText.c_str(), "--background-color", "white",
                     "--output", temporary.c_str(), svgPath.c_str(), static_cast<char *>(nullptr));
            ::_exit(127);
        }
        int status = 0;
        ::waitpid(pid, &status, 0);
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128;
        if (code == 127)
            return false;
        if (code != 0)
        {
            std::filesystem::remove(temporary);
            throw std::runtime_error(svgPath + ": rsvg-convert could not render it to PNG (exit " +
                                     std::to_string(code) + ")");
        }
        std::filesystem::rename(temporary, png);
        return true;
    }
} // namespace junction
