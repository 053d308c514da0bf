#include "framework/io/html_report.h"

#include <charconv>
#include <cstdio>
#include <cmath>
#include <stdexcept>

#include "framework/error.h"
#include "framework/io/html_text.h"
#include "framework/io/plot_envelope.h"
#include "framework/io/report_assets.h"

namespace blocksim {
namespace {

// A JSON string that is also safe inside <script>: '<' is written \u003c, so no
// signal name can close the block.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') out += '\\', out += static_cast<char>(c);
    else if (c == '<') out += "\\u003c";
    else if (c < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else out += static_cast<char>(c);
  }
  return out + "\"";
}

// The shortest text that reads back as the same double; JSON has no NaN or
// infinity, so a non-finite value is null (uPlot draws a gap).
void append_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[32];
  auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  out.append(buffer, end);
}

bool looks_numeric(const std::string& text) {
  double value = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

void write_table(std::ostream& out, const ReportTable& table) {
  out << "<table>\n<caption>" << html_escaped(table.caption) << "</caption>\n<tr>";
  for (const auto& h : table.header) out << "<th>" << html_escaped(h) << "</th>";
  out << "</tr>\n";
  for (const auto& row : table.rows) {
    if (row.size() != table.header.size())
      throw std::invalid_argument("report table '" + table.caption + "': a row of " + std::to_string(row.size()) +
                                  " cells under " + std::to_string(table.header.size()) + " headings");
    out << "<tr>";
    for (const auto& cell : row)
      out << (looks_numeric(cell) ? "<td class=\"number\">" : "<td>") << html_escaped(cell) << "</td>";
    out << "</tr>\n";
  }
  out << "</table>\n";
}

// One <script type="application/json"> block: a column's kept rows.
void write_data_block(std::ostream& out, const SimulationResult& r, size_t column, const std::string& unit,
                      const std::vector<size_t>& rows) {
  const size_t width = r.columns.size();
  std::string text = "{\"name\":" + json_string(r.columns[column]) + ",\"unit\":" + json_string(unit) +
                     ",\"rows\":" + std::to_string(rows.size()) + ",\"source_rows\":" + std::to_string(r.rows()) +
                     ",\"values\":[";
  for (size_t k = 0; k < rows.size(); ++k) {
    if (k) text += ',';
    append_number(text, r.values[rows[k] * width + column]);
  }
  text += "]}";
  out << "<script type=\"application/json\" class=\"signal-data\" data-signal=\"" << html_escaped(r.columns[column])
      << "\" data-rows=\"" << rows.size() << "\">" << text << "</script>\n";
}

void write_plots(std::ostream& out, const ReportRun& run) {
  const SimulationResult& r = *run.result;
  if (run.units.size() != r.columns.size())
    throw std::invalid_argument("report run '" + run.heading + "': " + std::to_string(run.units.size()) +
                                " units for " + std::to_string(r.columns.size()) + " columns");
  if (r.rows() == 0 || r.columns.size() < 2) return;
  const std::vector<size_t> rows = envelope_rows(r.values, r.columns.size(), kPlotColumns);
  out << "<h3>Signals</h3>\n<p class=\"note\">" << r.columns.size() - 1 << " logged signals, " << r.rows()
      << " rows";
  if (rows.size() < r.rows()) out << " (the plots show the min/max envelope: " << rows.size() << " rows)";
  out << ". Drag to zoom, wheel to zoom about the cursor, shift+wheel or arrow keys to pan, double-click for "
         "the whole run.</p>\n<div class=\"plots\"></div>\n";
  for (size_t c = 0; c < r.columns.size(); ++c) write_data_block(out, r, c, run.units[c], rows);
}

void write_run(std::ostream& out, const ReportRun& run, size_t index) {
  out << "<section class=\"run\" id=\"run-" << index << "\">\n<h2>" << html_escaped(run.heading) << "</h2>\n";
  if (!run.source.empty()) out << "<p class=\"source\">" << html_escaped(run.source) << "</p>\n";
  if (!run.drawing_svg.empty()) {
    // Graphviz's SVG opens with an XML declaration and a DOCTYPE, which HTML does not want.
    const auto svg = run.drawing_svg.find("<svg");
    out << "<figure class=\"drawing\">\n"
        << (svg == std::string::npos ? run.drawing_svg : run.drawing_svg.substr(svg)) << "</figure>\n";
  }
  // The plots first: they are what a reader opens the page for.
  if (run.result) write_plots(out, run);
  for (const auto& table : run.tables) write_table(out, table);
  out << "</section>\n";
}

}  // namespace

void write_html_report(std::ostream& out, const HtmlReport& report) {
  const ReportAssets& assets = report_assets();
  if (!assets.has_library())
    throw IoError("the HTML report's plotting library (" + std::string(assets.library_name) +
                  ") was not built in: run tools/bootstrap, which installs it into web/report with npm ci");
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>"
      << html_escaped(report.title) << "</title>\n<style>\n"
      << assets.library_style << "\n" << assets.page_style << "</style>\n</head>\n<body>\n<h1>"
      << html_escaped(report.title) << "</h1>\n";
  if (report.runs.size() > 1) {
    out << "<nav><ul>\n";
    for (size_t k = 0; k < report.runs.size(); ++k)
      out << "<li><a href=\"#run-" << k << "\">" << html_escaped(report.runs[k].heading) << "</a></li>\n";
    out << "</ul></nav>\n";
  }
  for (const auto& table : report.tables) write_table(out, table);
  for (size_t k = 0; k < report.runs.size(); ++k) write_run(out, report.runs[k], k);
  out << "<p class=\"note\">Plots drawn with " << assets.library_name << " " << assets.library_version
      << " (MIT licence, inlined below).</p>\n<script>\n/*\n"
      << assets.library_licence << "*/\n" << assets.library_script << "\n</script>\n<script>\n"
      << assets.page_script << "</script>\n</body>\n</html>\n";
}

}  // namespace blocksim
