// Outputs written whole or not at all: every file a command writes goes to
// "<path>.partial" first; main() renames them all after the command
// succeeded and removes them after any error.
#include "Commands.hpp"

#include "bedflow/material/InputError.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

namespace bedflow::material::cli {
namespace {

std::vector<std::pair<std::string, std::string>>& stagedFiles() {
    static std::vector<std::pair<std::string, std::string>> files;
    return files;
}

int& code() {
    static int c = 0;
    return c;
}

} // namespace

void setExitCode(int c) { code() = c; }
int exitCode() { return code(); }

std::string staged(const std::string& path, const std::string& option) {
    const std::string partial = path + ".partial";
    std::ofstream probe(partial);
    if (!probe) throw InputError(path + ": cannot open the file for writing (" + option + ")");
    stagedFiles().emplace_back(partial, path);
    return partial;
}

void commitOutputs() {
    namespace fs = std::filesystem;
    for (const auto& [partial, path] : stagedFiles()) {
        std::error_code ec;
        // An empty staging file was never written (a plot without gnuplot).
        if (fs::file_size(partial, ec) == 0 || ec) {
            fs::remove(partial, ec);
            continue;
        }
        fs::rename(partial, path, ec);
        if (ec) throw InputError(path + ": cannot replace the file (" + ec.message() + ")");
    }
    stagedFiles().clear();
}

void discardOutputs() {
    for (const auto& [partial, path] : stagedFiles()) std::remove(partial.c_str());
    stagedFiles().clear();
}

} // namespace bedflow::material::cli
