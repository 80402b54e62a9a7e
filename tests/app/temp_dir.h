// A scratch directory for one test, removed with everything in it when the
// test ends; files are written byte for byte.
#pragma once

#include <filesystem>
#include <string>

namespace lqapp::test {

class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    // The path of `name` inside the directory.
    std::string path(const std::string& name) const;
    // Writes `bytes` to `name` and returns its path.
    std::string write(const std::string& name, const std::string& bytes) const;

private:
    std::filesystem::path dir_;
};

// The whole content of a file.
std::string read_file(const std::string& path);

}  // namespace lqapp::test
