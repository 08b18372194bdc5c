// A figure of the report: panels of series, drawn by gnuplot (SVG terminal) from a tidy CSV
// written next to the report. Internal to rot_reports.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace rot::reports {

struct Series {
  std::string name;
  std::vector<double> x, y, lo, hi;  // lo/hi: an optional band (e.g. min-max over seeds)
  std::string with = "linespoints";  // gnuplot plot style
  int color = -1;                    // palette index; -1: by position
  int dash = 1;                      // gnuplot dash type
};

struct Panel {
  std::string title, xlabel, ylabel;
  bool logx = false, logy = false;
  std::vector<Series> series;
  // Guide functions: (gnuplot expression in x, legend title).
  std::vector<std::pair<std::string, std::string>> guides;
  std::string settings;  // extra gnuplot commands for this panel (tics, objects, ranges)
};

struct Figure {
  std::string id, title, caption;
  std::vector<Panel> panels;
  int columns = 1;
  int width = 960, row_height = 440;
  // Filled by draw():
  std::string svg;       // the inline SVG (ids prefixed by the figure id), empty on failure
  std::string error;     // why the figure could not be drawn
  std::string warnings;  // gnuplot's warnings, if any
  std::string data_file, svg_file;  // relative to the report folder
};

// Writes data/<id>.csv and figures/<id>.gp, runs gnuplot on the script, checks its exit
// status and that the SVG is non-empty; on success fills fig.svg, else fig.error.
bool draw(Figure& fig, const std::filesystem::path& out_dir, const std::string& gnuplot);

}  // namespace rot::reports
