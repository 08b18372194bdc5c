// Tests of the report (label `report`), as a reader sees it: the committed fixture study
// folder (synthetic numbers following API.md's data contracts) rendered and opened in
// headless Chromium; bad input named in the page; the regression gate's arithmetic.
// ReaderView.QuickStudiesReport checks a real report the same way when the quick pipeline
// (tests/quick_pipeline.sh) points ROT_REPORT_CHECK_DIR at it.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <fstream>
#include <regex>
#include <sstream>
#include <map>
#include <tuple>

#include <nlohmann/json.hpp>
#include <rot_reports/report.hpp>

namespace fs = std::filesystem;
using namespace rot::reports;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t pos = 0; (pos = text.find(what, pos)) != std::string::npos; pos += what.size()) ++n;
  return n;
}

// A fresh copy of the fixture study folder, to corrupt.
fs::path fixture_copy(const std::string& name) {
  const fs::path dir = fs::path(ROT_REPORT_TEST_OUT) / ("in-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(fs::path(ROT_REPORT_FIXTURES) / "study"))
    fs::copy_file(e.path(), dir / e.path().filename());
  return dir;
}

bool has_diagnostic(const std::vector<Diagnostic>& ds, const std::string& file, const std::string& fragment) {
  for (const auto& d : ds)
    if (d.file == file && d.message.find(fragment) != std::string::npos) return true;
  return false;
}
std::string all(const std::vector<Diagnostic>& ds) {
  std::string s;
  for (const auto& d : ds) s += to_string(d) + "\n";
  return s;
}

struct Run {
  int status;
  std::string out, err;
};
std::string fmt_size(int w, int h) { return " --window-size=" + std::to_string(w) + "," + std::to_string(h); }

// Runs a headless Chromium command. A headless Chromium now and then never returns from a
// --screenshot (seen once in a clean-clone run: 5 min on section-accuracy.html, no output):
// each attempt gets 120 s (coreutils timeout, then SIGKILL) and a timed-out attempt is run
// again, up to three times; what the page shows is checked as before.
Run run(const std::string& command, const fs::path& scratch) {
  const fs::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  int status = 0;
  for (int attempt = 1; attempt <= 3; ++attempt) {
    status = std::system(("timeout -k 5 120 " + command + " >" + out.string() + " 2>" + err.string()).c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (code != 124 && code != 137) break;
  }
  return {status, slurp(out), slurp(err)};
}


// The window the layout is checked at, and each section's height budget there (px): a
// section that grows past it has become a wall to scroll past rather than something read.
constexpr int kWidth = 1400, kFirstScreen = 900;
const std::map<std::string, int> kHeightBudget = {
    {"header", 400},       {"ledger", 1700}, {"problems", 2500}, {"run", 1200},    {"thorough", 1500},
    {"drift", 6500},       {"reynolds", 1800}, {"drift-sweep", 2500}, {"accuracy", 9000}, {"interpolation", 2600}, {"blend", 7000}, {"resample", 2600}, {"gimbal", 1300},
    {"cost", 5000},        {"peers", 3000},  {"gate", 3000}};

std::string unescape_html(std::string s) {
  for (const auto& [from, to] : {std::pair{"&lt;", "<"}, std::pair{"&gt;", ">"}, std::pair{"&quot;", "\""}, std::pair{"&amp;", "&"}})
    for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += std::string(to).size())
      s.replace(at, std::string(from).size(), to);
  return s;
}

// `page` laid out by Chromium at kWidth, with tests/layout_probe.js run in a copy of it (the
// report has no script and forbids one: the copy drops the Content-Security-Policy line).
nlohmann::json measure(const std::string& base, const fs::path& page, const fs::path& scratch) {
  std::string h = slurp(page);
  const auto csp = h.find("<meta http-equiv=\"Content-Security-Policy\"");
  if (csp != std::string::npos) h.erase(csp, h.find('>', csp) + 1 - csp);
  const auto end = h.rfind("</body>");
  EXPECT_NE(end, std::string::npos);
  h.insert(end, "<script>\n" + slurp(ROT_REPORT_LAYOUT_PROBE) + "\n</script>\n");
  const fs::path copy = page.parent_path() / ("layout-probe-" + page.filename().string());
  { std::ofstream(copy, std::ios::binary) << h; }
  const Run r = run(base + fmt_size(kWidth, kFirstScreen) + " --dump-dom file://" + fs::absolute(copy).string(), scratch);
  fs::remove(copy);
  EXPECT_EQ(r.status, 0) << r.err;
  const auto at = r.out.rfind("<pre id=\"layout-json\">");  // the probe's comment names it too
  if (at == std::string::npos) {
    ADD_FAILURE() << "the layout probe wrote nothing for " << page;
    return nlohmann::json::object();
  }
  const auto from = at + std::string("<pre id=\"layout-json\">").size();
  return nlohmann::json::parse(unescape_html(r.out.substr(from, r.out.find("</pre>", from) - from)));
}

// The layout checks at 1 400 px and the screenshots (screenshots/ beside the report): the
// first screen, and the top of each section alone.
Run layout_and_screenshots(const std::string& base, const fs::path& report_dir, const fs::path& scratch) {
  const nlohmann::json m = measure(base, report_dir / "index.html", scratch);
  EXPECT_LE(m.value("scroll_width", 1 << 20), kWidth) << "the page is wider than the window: " << m["overflow"].dump();
  EXPECT_TRUE(m["overflow"].empty()) << "elements beyond the right edge at " << kWidth << " px: " << m["overflow"].dump();
  EXPECT_GT(m.value("glance_bottom", -1), 0) << "no claim -> verdict table";
  EXPECT_LE(m.value("glance_bottom", 1 << 20), kFirstScreen) << "the claim -> verdict table does not fit the first screen";
  std::vector<std::string> ids;
  for (const auto& sec : m["sections"]) {
    const std::string id = sec.value("id", std::string());
    ids.push_back(id);
    const auto budget = kHeightBudget.find(id);
    if (budget == kHeightBudget.end()) {
      ADD_FAILURE() << "section " << id << " has no height budget in report_test.cpp";
      continue;
    }
    EXPECT_LE(sec.value("height", 0), budget->second) << "section " << id << " is taller than its budget at " << kWidth << " px";
  }
  int figures = 0;
  for (const auto& f : m["figures"]) {
    ++figures;
    const std::string id = f.value("id", std::string());
    EXPECT_GE(f.value("areas", 0), 1) << id << ": no plot area recorded";
    EXPECT_TRUE(f["outside"].empty()) << id << ": texts outside the figure's frame: " << f["outside"].dump();
    EXPECT_TRUE(f["overlaps"].empty()) << id << ": texts overlapping each other: " << f["overlaps"].dump();
    EXPECT_TRUE(f["over_plot"].empty()) << id << ": texts (legend, labels) over a plot area: " << f["over_plot"].dump();
  }
  EXPECT_GT(figures, 0);
  // The separate pages of the long tables fit the width too (their headers are sticky).
  for (const auto& e : fs::directory_iterator(report_dir))
    if (e.path().extension() == ".html" && e.path().filename() != "index.html" &&
        e.path().filename().string().rfind("layout-probe-", 0) != 0) {
      const nlohmann::json p = measure(base, e.path(), scratch);
      EXPECT_LE(p.value("scroll_width", 1 << 20), kWidth) << e.path().filename() << " is wider than the window";
      EXPECT_TRUE(p["overflow"].empty()) << e.path().filename() << ": " << p["overflow"].dump();
    }

  const fs::path shots = report_dir / "screenshots";
  fs::remove_all(shots);
  fs::create_directories(shots);
  const std::string url = "file://" + fs::absolute(report_dir / "index.html").string();
  Run first = run(base + " --hide-scrollbars" + fmt_size(kWidth, kFirstScreen) + " --screenshot=" + (shots / "first-screen.png").string() + " " + url, scratch);
  EXPECT_EQ(first.status, 0) << first.err;
  EXPECT_TRUE(fs::exists(shots / "first-screen.png")) << first.err;
  const std::string page = slurp(report_dir / "index.html");
  for (const auto& id : ids) {
    if (id == "header") continue;
    std::string h = page;
    h.insert(h.find("</head>"), "<style>body > *:not(#" + id + ") { display: none !important; }</style>\n");
    const fs::path copy = report_dir / ("section-" + id + ".html");
    { std::ofstream(copy, std::ios::binary) << h; }
    const fs::path png = shots / ("section-" + id + ".png");
    const Run r = run(base + " --hide-scrollbars" + fmt_size(kWidth, kFirstScreen) + " --screenshot=" + png.string() +
                          " file://" + fs::absolute(copy).string(), scratch);
    fs::remove(copy);
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_TRUE(fs::exists(png)) << id;
    if (fs::exists(png)) {
      EXPECT_GT(fs::file_size(png), 5000u) << id;
    }
  }
  return first;
}

// Opens index.html in headless Chromium (a fresh profile, no network services), dumps the
// DOM, writes a screenshot next to the report, and checks what a reader would: no console
// errors, every figure a non-empty SVG, a verdict for each of C1–C29.
void check_in_chromium(const fs::path& report_dir) {
  const std::string chromium = ROT_CHROMIUM;
  if (chromium.empty()) GTEST_SKIP() << "chromium not found at configure time (make deps installs it)";
  const fs::path scratch = fs::path(ROT_REPORT_TEST_OUT) / ("chromium-" + report_dir.filename().string());
  fs::remove_all(scratch);
  fs::create_directories(scratch / "profile");
  const std::string base = chromium +
                           " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                           " --disable-background-networking --disable-component-update --disable-sync"
                           " --disable-dev-shm-usage --user-data-dir=" + (scratch / "profile").string() +
                           " --enable-logging=stderr --v=0";
  const std::string url = "file://" + fs::absolute(report_dir / "index.html").string();
  const Run dom = run(base + " --dump-dom " + url, scratch);
  ASSERT_EQ(dom.status, 0) << dom.err;
  const Run pic = layout_and_screenshots(base, report_dir, scratch);
  // Console messages are logged as "...:INFO:CONSOLE(line)] "message", source: ..." lines.
  for (const std::string* log : {&dom.err, &pic.err}) {
    std::istringstream lines(*log);
    for (std::string line; std::getline(lines, line);)
      EXPECT_EQ(line.find(":CONSOLE("), std::string::npos) << "console message: " << line;
  }
  const std::string& d = dom.out;
  ASSERT_NE(d.find("</html>"), std::string::npos) << "no DOM dumped";
  // Every figure: drawn, with an inline SVG that holds drawing elements.
  const int figures = count_of(d, "<figure ");
  EXPECT_GT(figures, 0);
  EXPECT_EQ(count_of(d, "class=\"failed\""), 0) << "a figure could not be drawn";
  // (std::regex recurses per character in libstdc++ and overflows the stack on a page this
  // size, so the figures are cut out by hand.)
  int drawn = 0;
  for (std::size_t at = d.find("<figure "); at != std::string::npos; at = d.find("<figure ", at + 1)) {
    const std::size_t end = d.find("</figure>", at);
    ASSERT_NE(end, std::string::npos);
    const std::string body = d.substr(at, end - at);
    const auto svg = body.find("<svg");
    ASSERT_NE(svg, std::string::npos) << "a figure without an SVG: " << body.substr(0, 300);
    EXPECT_GT(count_of(body, "<path"), 5) << "an SVG with (almost) nothing drawn: " << body.substr(0, 200);
    ++drawn;
  }
  EXPECT_EQ(drawn, figures);
  // Every claim of the ledger has a verdict cell.
  const auto ledger = d.find("id=\"ledger-table\"");
  ASSERT_NE(ledger, std::string::npos);
  const std::string table = d.substr(ledger, d.find("</table>", ledger) - ledger);
  for (int c = 1; c <= 29; ++c) {
    const std::string head = "<tr id=\"ledger-table-C" + std::to_string(c) + "\"><td class=\"rowhead\">C" + std::to_string(c) + "</td>";
    const std::size_t row_at = table.find(head);
    ASSERT_NE(row_at, std::string::npos) << "C" << c << " is not in the ledger";
    const std::string row = table.substr(row_at, table.find("</tr>", row_at) - row_at);
    const std::regex row_re("<tr id=\"ledger-table-C" + std::to_string(c) + "\"><td class=\"rowhead\">C" + std::to_string(c) +
                            "</td><td>[^<]*</td><td class=\"verdict [a-z]+\">(<a [^>]*>)?[a-z ]+");
    EXPECT_TRUE(std::regex_search(row, row_re)) << "C" << c << " has no verdict cell: " << row;
  }
  // Self-contained: nothing fetched from the network (the SVG namespace URIs are names,
  // not fetches).
  for (const char* fetch : {"src=\"http", "href=\"http", "url(http", "@import", "<link", "<img", "<iframe"})
    EXPECT_EQ(d.find(fetch), std::string::npos) << fetch;
  EXPECT_EQ(d.find("<script"), std::string::npos);
}

}  // namespace

TEST(ReaderView, FixtureReportRendersAndOpensCleanly) {
  const Dataset data = load_dataset(fs::path(ROT_REPORT_FIXTURES) / "study");
  EXPECT_TRUE(data.diagnostics.empty()) << all(data.diagnostics);
  const fs::path out = fs::path(ROT_REPORT_TEST_OUT) / "fixture-report";
  fs::remove_all(out);
  const ReportResult r = render_report(data, {fs::path(ROT_REPORT_FIXTURES) / "study", out, "gnuplot", std::nullopt});
  EXPECT_EQ(r.figures_failed, 0) << all(r.diagnostics);
  EXPECT_GE(r.figures_ok, 10);
  const std::string html = slurp(r.index_html), md = slurp(r.summary_md);
  // The page holds every table, in its flow, folded, or linked to its own page; summary.md
  // the short version: the verdicts and the headline tables, within 200 lines.
  for (const char* title : {"Claim → verdict at a glance", "Details of each verdict", "Fitted growth", "Error in u — double",
                            "Operation counts", "Measured speed"})
    EXPECT_NE(html.find(title), std::string::npos) << title;
  EXPECT_NE(html.find("<details id=\"ledger-table-details\">"), std::string::npos) << "the ledger's details are not folded";
  const std::string tables = slurp(out / "accuracy-tables.html");
  EXPECT_NE(tables.find("<table id=\"accuracy-double\" class=\"sticky\">"), std::string::npos) << "the full accuracy tables' page";
  EXPECT_NE(html.find("href=\"accuracy-tables.html#accuracy-double\""), std::string::npos);
  for (const char* title : {"Claim → verdict at a glance", "Operation counts", "Data behind the figures"})
    EXPECT_NE(md.find(title), std::string::npos) << title;
  for (int c = 1; c <= 29; ++c) EXPECT_NE(md.find("| C" + std::to_string(c) + " |"), std::string::npos) << "C" << c;
  EXPECT_LE(count_of(md, "\n"), 200) << "summary.md is longer than 200 lines";
  EXPECT_LE(fs::file_size(r.index_html), 2u << 20) << "index.html is over 2 MB";
  // Claims absent from claims.json get no verdict of the report's own.
  EXPECT_EQ(count_of(html, "no evidence yet</td>"), 29 - 6);
  // Every figure's data file is next to the report and linked from its caption.
  for (const auto& e : fs::directory_iterator(out / "figures"))
    if (e.path().extension() == ".svg") {
      const std::string id = e.path().stem().string();
      EXPECT_TRUE(fs::exists(out / "data" / (id + ".csv"))) << id;
      EXPECT_NE(html.find("href=\"data/" + id + ".csv\""), std::string::npos) << id;
    }
  EXPECT_FALSE(fs::exists(out / "index.html.tmp"));
  check_in_chromium(out);
}

TEST(ReaderView, QuickStudiesReport) {
  const char* dir = std::getenv("ROT_REPORT_CHECK_DIR");
  if (!dir) GTEST_SKIP() << "run by tests/quick_pipeline.sh on the report of the quick studies";
  check_in_chromium(dir);
}

// Issue 19: the Cost section's headline ratio of an operation is rot / the faster peer in its
// worst input pattern. The fixture's quat_mul (double) is 1.05 in throughput and latency;
// a window pattern where rot takes 3.0 ns against Eigen's 2.0 and glm's 2.5 makes it 1.50.
TEST(CostSection, WorstPatternIsTheLargestRatioOverThePatterns) {
  const fs::path in = fixture_copy("bench-window");
  nlohmann::json b = nlohmann::json::parse(slurp(in / "bench.json"));
  for (const auto& [impl, ns] : std::vector<std::pair<std::string, double>>{{"rot", 3.0}, {"eigen", 2.0}, {"glm", 2.5}}) {
    const std::string run = "quat_mul/" + impl + "/double/window";
    b["benchmarks"].push_back({{"name", run + "_median"}, {"run_name", run}, {"run_type", "aggregate"}, {"aggregate_name", "median"},
                               {"real_time", ns}, {"cpu_time", ns}, {"time_unit", "ns"}, {"ns_per_op", ns}});
  }
  std::ofstream(in / "bench.json") << b.dump();
  const Dataset data = load_dataset(in);
  const fs::path out = fs::path(ROT_REPORT_TEST_OUT) / "bench-window-report";
  fs::remove_all(out);
  const ReportResult r = render_report(data, {in, out, "gnuplot", std::nullopt});
  const std::string md = slurp(r.summary_md);
  EXPECT_NE(md.find("| operation | scalar | -O2 throughput | -O2 latency | -O2 window | -O2 worst pattern | -O3n throughput"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| quat_mul | double | 1.05 (Eigen) ⚠ | 1.05 (Eigen) ⚠ | 1.50 (Eigen) ⚠ | 1.50 (window, Eigen) ⚠ |"), std::string::npos)
      << md;
  // An operation without the window pattern shows "—" there and the worst of the patterns it has.
  EXPECT_TRUE(std::regex_search(md, std::regex(R"(\| mat_mul \| double \| [^|]+ \| [^|]+ \| — \| [^|(]+\((throughput|latency), )"))) << md;
}

// Issue 19: an accuracy cell in double is marked (class "over") when the library's max is more
// than 2u above the operation's correctly rounded floor (the floor's worst over the regimes),
// not at 2u; a peer's cells and the floor's own are never marked.
TEST(AccuracySection, cellsMoreThanTwoUAboveTheFloorAreMarked) {
  const fs::path in = fixture_copy("accuracy-goal");
  std::string csv = slurp(in / "accuracy.csv");
  for (const auto& [op, alg, regime, value] : std::vector<std::tuple<std::string, std::string, std::string, double>>{
           {"goal_op", "correctly-rounded", "uniform", 1.25},
           {"goal_op", "correctly-rounded", "near-pi", 0.5},  // the floor is the worst regime's: 1.25
           {"goal_op", "rot", "uniform", 3.25},                // = floor + 2u: met
           {"goal_op", "rot", "near-pi", 3.375},               // 2.125u above: marked
           {"goal_op", "eigen", "uniform", 10.5}})             // a peer: not marked
    csv += "accuracy,double," + op + "," + alg + "," + regime + ",max_u," + std::to_string(value) + "\n";
  write_file_atomically(in / "accuracy.csv", csv);
  const Dataset data = load_dataset(in);
  const fs::path out = fs::path(ROT_REPORT_TEST_OUT) / "accuracy-goal-report";
  fs::remove_all(out);
  render_report(data, {in, out, "gnuplot", std::nullopt});
  const std::string tables = slurp(out / "accuracy-tables.html");
  const auto row_of = [&](const std::string& alg) {
    const std::size_t at = tables.find(">goal_op</td><td>" + alg + "</td>");
    EXPECT_NE(at, std::string::npos) << alg;
    return at == std::string::npos ? std::string() : tables.substr(at, tables.find("</tr>", at) - at);
  };
  const std::string rot_row = row_of("rot"), eigen_row = row_of("eigen"), floor_row = row_of("correctly-rounded");
  EXPECT_EQ(count_of(rot_row, "num over"), 1) << rot_row;
  EXPECT_NE(rot_row.find("class=\"num over\">3.38"), std::string::npos) << rot_row;
  EXPECT_EQ(count_of(eigen_row, "over"), 0) << eigen_row;
  EXPECT_EQ(count_of(floor_row, "over"), 0) << floor_row;
}

TEST(BadInput, TruncatedLastLineIsNamedAndTheRestRenders) {
  const fs::path in = fixture_copy("truncated");
  std::string csv = slurp(in / "drift.csv");
  csv.resize(csv.size() - 25);  // cut the last record short, no final newline
  write_file_atomically(in / "drift.csv", csv);
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "drift.csv", "truncated")) << all(data.diagnostics);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "drift.csv", "line 1081")) << all(data.diagnostics);
  EXPECT_EQ(data.drift.size(), 1079u);  // the 1079 complete records are kept
  const fs::path out = fs::path(ROT_REPORT_TEST_OUT) / "truncated-report";
  const ReportResult r = render_report(data, {in, out, "gnuplot", std::nullopt});
  EXPECT_EQ(r.figures_failed, 0);
  const std::string html = slurp(r.index_html);
  EXPECT_NE(html.find("<b>drift.csv</b>: line 1081"), std::string::npos);
  EXPECT_NE(html.find("Error in u — double"), std::string::npos);  // the rest renders
}

TEST(BadInput, MissingStudyIsNamed) {
  const fs::path in = fixture_copy("missing");
  fs::remove(in / "accuracy.csv");
  fs::remove(in / "lecture.csv");
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "accuracy.csv", "not found")) << all(data.diagnostics);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "lecture.csv", "not found")) << all(data.diagnostics);
  const ReportResult r = render_report(data, {in, fs::path(ROT_REPORT_TEST_OUT) / "missing-report", "gnuplot", std::nullopt});
  const std::string html = slurp(r.index_html);
  EXPECT_NE(html.find("<b>accuracy.csv</b>: not found"), std::string::npos);
  EXPECT_NE(html.find("No lecture data"), std::string::npos);
  EXPECT_NE(html.find("Fitted growth"), std::string::npos);
}

TEST(BadInput, SidecarOfAnotherSchemaIsRefusedAndNamed) {
  const fs::path in = fixture_copy("schema");
  nlohmann::json side = nlohmann::json::parse(slurp(in / "lecture.json"));
  side["schema_version"] = 2;
  write_file_atomically(in / "lecture.json", side.dump());
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "lecture.json", "schema_version 2")) << all(data.diagnostics);
  EXPECT_TRUE(data.lecture.empty());
  EXPECT_FALSE(data.drift.empty());
}

TEST(BadInput, SidecarOfAnotherToolVersionIsNamed) {
  const fs::path in = fixture_copy("version");
  nlohmann::json side = nlohmann::json::parse(slurp(in / "drift.json"));
  side["tool_version"] = "0.0.1";
  write_file_atomically(in / "drift.json", side.dump());
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "drift.json", "rotcheck 0.0.1")) << all(data.diagnostics);
  EXPECT_FALSE(data.drift.empty());  // the data are still shown, flagged
}

TEST(BadInput, MissingColumnAndNonNumericValueAreNamed) {
  const fs::path in = fixture_copy("columns");
  std::string fits = slurp(in / "drift_fits.csv");
  fits.replace(fits.find("c_sqrtN_max"), 11, "c_max");
  write_file_atomically(in / "drift_fits.csv", fits);
  std::string gimbal = slurp(in / "gimbal.csv");
  const auto second_line = gimbal.find('\n') + 1;
  gimbal.replace(gimbal.find(",sigma_min,", second_line) + 11, 3, "abc");
  write_file_atomically(in / "gimbal.csv", gimbal);
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "drift_fits.csv", "c_sqrtN_max")) << all(data.diagnostics);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "gimbal.csv", "line 2")) << all(data.diagnostics);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "gimbal.csv", "not a number")) << all(data.diagnostics);
}

TEST(BadInput, InvalidClaimsLeaveEveryClaimWithoutInventedVerdict) {
  const fs::path in = fixture_copy("claims");
  write_file_atomically(in / "claims.json", "[{\"claim\": \"C1\", ");
  const Dataset data = load_dataset(in);
  EXPECT_TRUE(has_diagnostic(data.diagnostics, "claims.json", "not valid JSON")) << all(data.diagnostics);
  const ReportResult r = render_report(data, {in, fs::path(ROT_REPORT_TEST_OUT) / "claims-report", "gnuplot", std::nullopt});
  EXPECT_EQ(count_of(slurp(r.index_html), "no evidence yet</td>"), 29);
}

TEST(BadInput, GnuplotFailureIsReportedInThePage) {
  const Dataset data = load_dataset(fs::path(ROT_REPORT_FIXTURES) / "study");
  const ReportResult r = render_report(data, {"fixture", fs::path(ROT_REPORT_TEST_OUT) / "nognuplot-report", "false", std::nullopt});
  EXPECT_EQ(r.figures_ok, 0);
  EXPECT_GT(r.figures_failed, 0);
  const std::string html = slurp(r.index_html);
  EXPECT_NE(html.find("could not be drawn: gnuplot failed (exit status 1) on figures/gimbal-sigma.gp"), std::string::npos);
}

// ---- the regression gate ------------------------------------------------------------
namespace {
BaselineCheck::Line line_of(const BaselineCheck& c, const std::string& key) {
  for (const auto& l : c.lines)
    if (l.key == key) return l;
  return {key, 0, 0, 0, "absent"};
}
}  // namespace

TEST(Baseline, FreshRunMatchesItsOwnBaseline) {
  const Dataset data = load_dataset(fs::path(ROT_REPORT_FIXTURES) / "study");
  const fs::path file = fs::path(ROT_REPORT_TEST_OUT) / "baseline-self.json";
  fs::create_directories(file.parent_path());
  write_file_atomically(file, baseline_json(data).dump(1));
  const BaselineCheck c = check_baseline(data, file);
  EXPECT_FALSE(c.failed());
  EXPECT_FALSE(c.lines.empty());
  for (const auto& l : c.lines) EXPECT_EQ(l.status, "same") << l.key;
}

TEST(Baseline, WorseBeyondTheMarginFailsAndNamesTheFigure) {
  Dataset data = load_dataset(fs::path(ROT_REPORT_FIXTURES) / "study");
  const fs::path file = fs::path(ROT_REPORT_TEST_OUT) / "baseline-worse.json";
  write_file_atomically(file, baseline_json(data).dump(1));
  const std::string acc_key = "accuracy.max_u/double/slerp/rot";
  const double before = line_of(check_baseline(data, file), acc_key).base;
  ASSERT_GT(before, 0);
  // Raise the worst regime of double slerp by exactly its margin, then by a little more.
  double* worst = nullptr;
  for (auto& r : data.accuracy)
    if (r.scalar == "double" && r.operation == "slerp" && r.metric == "max_u" && (!worst || r.value > *worst)) worst = &r.value;
  const double allowed = std::max(0.05 * before, 0.25);
  *worst = before + allowed;
  EXPECT_EQ(line_of(check_baseline(data, file), acc_key).status, "same");
  *worst = before + allowed * 1.01;
  BaselineCheck c = check_baseline(data, file);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(line_of(c, acc_key).status, "worse");
  *worst = before - 2 * allowed;
  EXPECT_EQ(line_of(check_baseline(data, file), acc_key).status, "better");
  EXPECT_FALSE(check_baseline(data, file).failed());  // improvements are reported, not failures

  // Drift fits (metric angle_u): exponent and c_sqrtN, 25 % relative, two-sided: a fall
  // beyond the margin fails too ("changed").
  auto& fit = data.drift_fits.front();
  ASSERT_EQ(fit.metric, "angle_u");
  const std::string tail = fit.scalar + "/" + fit.representation + "/" + fit.policy + "/" + fit.generator + "/" + fit.metric;
  const std::string fit_key = "drift.exponent/" + tail, c_key = "drift.c_sqrtN/" + tail;
  const double e0 = fit.exponent, c0 = fit.c_sqrtN;
  for (auto [value, key, base] : {std::tuple{&fit.exponent, fit_key, e0}, std::tuple{&fit.c_sqrtN, c_key, c0}}) {
    *value = base * 1.24;
    EXPECT_EQ(line_of(check_baseline(data, file), key).status, "same") << key;
    *value = base * 1.26;
    EXPECT_EQ(line_of(check_baseline(data, file), key).status, "worse") << key;
    *value = base * 0.76;
    EXPECT_EQ(line_of(check_baseline(data, file), key).status, "same") << key;
    *value = base / 1.5;
    BaselineCheck down = check_baseline(data, file);
    EXPECT_EQ(line_of(down, key).status, "changed") << key;
    EXPECT_TRUE(down.failed()) << key;
    *value = base;
  }

  // A new NaN fails at once.
  for (auto& r : data.accuracy)
    if (r.metric == "nan_count" && r.scalar == "float") {
      r.value = 1;
      break;
    }
  bool nan_worse = false;
  for (const auto& l : check_baseline(data, file).lines) nan_worse |= l.key.rfind("accuracy.nan_count/float/", 0) == 0 && l.status == "worse";
  EXPECT_TRUE(nan_worse);
}

TEST(Baseline, MissingFigureAndOtherConfigurationFail) {
  Dataset data = load_dataset(fs::path(ROT_REPORT_FIXTURES) / "study");
  const fs::path file = fs::path(ROT_REPORT_TEST_OUT) / "baseline-config.json";
  write_file_atomically(file, baseline_json(data).dump(1));
  data.drift_fits.clear();
  BaselineCheck c = check_baseline(data, file);
  EXPECT_TRUE(c.failed());
  EXPECT_EQ(line_of(c, "drift.exponent/double/matrix/none/uniform/angle_u").status, "missing");
  data.sidecars["drift"]["preset"] = "default";
  c = check_baseline(data, file);
  ASSERT_FALSE(c.problems.empty());
  EXPECT_NE(c.problems.front().find("another study configuration"), std::string::npos);
  EXPECT_TRUE(check_baseline(data, fs::path(ROT_REPORT_TEST_OUT) / "no-such-baseline.json").failed());
}
