#include "Commands.hpp"

#include "bedflow/material/InputError.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace bedflow::material::cli {

std::string directoryOf(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

std::string fmtRate(double rate) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%g 1/s", rate);
    return buffer;
}

void plotPng(const std::string& png, const std::string& title, const std::string& xLabel,
             const std::string& yLabel, const std::vector<PlotSeries>& series) {
    if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
        std::cerr << "material-analysis: notice: gnuplot not found, so " << png
                  << " was not drawn (install gnuplot-nox to get plots); results are unaffected\n";
        return;
    }
    const std::string data = png + ".dat";
    const std::string script = png + ".gp";
    {
        std::ofstream d(data);
        if (!d) throw InputError(data + ": cannot open the file for writing (plot data)");
        for (const auto& s : series) {
            for (std::size_t k = 0; k < s.x.size(); ++k) d << s.x[k] << ' ' << s.y[k] << '\n';
            d << "\n\n";
        }
    }
    std::ofstream g(script);
    if (!g) throw InputError(script + ": cannot open the file for writing (plot script)");
    g << "set terminal png size 1000,700\nset output '" << staged(png, "--plot") << "'\n"
      << "set title '" << title << "' noenhanced\nset xlabel '" << xLabel << "' noenhanced\n"
      << "set ylabel '" << yLabel << "' noenhanced\nset key outside right noenhanced\nset grid\nplot ";
    for (std::size_t i = 0; i < series.size(); ++i)
        g << (i ? ", " : "") << "'" << data << "' index " << i << " with "
          << (series[i].points ? "points pt 7 ps 0.3" : "lines lw 2") << " title '" << series[i].title << "'";
    g << '\n';
    g.close();
    const std::string command = "gnuplot '" + script + "' 2> '" + png + ".log'";
    if (std::system(command.c_str()) != 0)
        std::cerr << "material-analysis: notice: gnuplot failed to draw " << png << " (see " << png
                  << ".log); results are unaffected\n";
    else {
        std::remove(data.c_str());
        std::remove(script.c_str());
        std::remove((png + ".log").c_str());
    }
}

} // namespace bedflow::material::cli
