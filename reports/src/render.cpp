// The report: sections of tables and figures built from the Dataset (one file per section in
// sections/, each reading the Dataset and returning its part of the document), rendered as a
// self-contained HTML page (inline SVG and CSS, a print stylesheet, no script, no network) and
// as a short Markdown summary. Numbers are selected, sorted and formatted, never recomputed:
// the only reductions are the median/min/max of the seeds at one checkpoint, which pick
// values the study wrote.
#include <fstream>
#include <unistd.h>

#include "sections/common.hpp"

namespace rot::reports {

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    out.flush();
    if (!out) throw std::runtime_error("error while writing " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

ReportResult render_report(const Dataset& data, const ReportOptions& options) {
  using namespace detail;
  std::filesystem::create_directories(options.out);
  Document doc;
  doc.first_screen = first_screen(data, options);
  // Reading order. A new study adds a file in sections/ and a line here.
  for (Section s : {ledger_section(data), header_section(data, options), thorough_section(data), drift_section(data), drift_sweep_section(data), reynolds_section(data),
                    accuracy_section(data), interpolation_section(data), blend_section(data), resample_section(data), gimbal_section(data),
                    cost_section(data), peers_section(data)})
    if (!s.empty()) doc.sections.push_back(std::move(s));
  if (options.baseline) doc.sections.push_back(gate_section(*options.baseline));

  ReportResult result;
  result.diagnostics = data.diagnostics;
  for (Section& s : doc.sections)
    for (Figure& f : s.figures) {
      if (draw(f, options.out, options.gnuplot)) ++result.figures_ok;
      else {
        ++result.figures_failed;
        result.diagnostics.push_back({Diagnostic::Level::error, "figures/" + f.id + ".gp", "figure not drawn: " + f.error});
      }
    }
  result.index_html = options.out / "index.html";
  result.summary_md = options.out / "summary.md";
  write_file_atomically(result.index_html, render_html(doc, result.diagnostics));
  write_file_atomically(result.summary_md, render_markdown(doc, result.diagnostics));
  for (const auto& [name, content] : render_pages(doc)) write_file_atomically(options.out / name, content);
  return result;
}

}  // namespace rot::reports
