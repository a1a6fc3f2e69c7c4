// The subcommands of material-analysis; each file adds one to the app.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace bedflow::material::cli {

void addJcFit(CLI::App& app);
void addFracture(CLI::App& app);
void addSynth(CLI::App& app);
void addTensile(CLI::App& app);
void addShtb(CLI::App& app);
void addShtbBatch(CLI::App& app);
void addSensitivity(CLI::App& app);
void addDimples(CLI::App& app);

//- Where to write the output `path` (named by its command-line `option`
//- in messages): a staging file that commitOutputs() renames onto it after
//- the command succeeded, and discardOutputs() removes after an error.
std::string staged(const std::string& path, const std::string& option);
void commitOutputs();
void discardOutputs();

//- A command that wrote its outputs whole but whose result is not to be
//- trusted (jc-fit: no convergence, a parameter on its bound) sets exit code
//- 4; main() returns it after committing the outputs.
void setExitCode(int code);
int exitCode();

//- Directory part of a path ("" if none), for paths relative to a manifest.
std::string directoryOf(const std::string& path);

//- "350 1/s", "0.00028 1/s": a strain rate for labels.
std::string fmtRate(double rate);

//- Draw series with gnuplot into a PNG; prints a notice (not a failure) when
//- gnuplot is missing. Each series: title, x, y, "points" or "lines".
struct PlotSeries {
    std::string title;
    std::vector<double> x, y;
    bool points = false;
};
void plotPng(const std::string& png, const std::string& title, const std::string& xLabel,
             const std::string& yLabel, const std::vector<PlotSeries>& series);

} // namespace bedflow::material::cli
