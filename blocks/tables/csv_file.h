// A numeric CSV file with a header row, read whole: what FromFile and the lookup
// tables take their data from. Blocks may use only the block API, so this small
// reader lives here rather than in framework/io (which writes results).
//   time,x,y        <- header: column names
//   0,1.5,2         <- one row per line, every cell a number
// Blank lines and lines starting with '#' are skipped; cells may be quoted names in
// the header. Every failure is a ParamError naming the block's parameter and the
// file's line, so the loader reports it at the block.
#pragma once

#include <string>
#include <vector>

namespace blocksim::blocks {

struct CsvFile {
  std::string path;
  std::vector<std::string> names;          // header, in file order
  std::vector<std::vector<double>> columns;  // columns[c][row]

  // Index of the column called `name`; ParamError(param) listing the columns if absent.
  size_t column_index(const std::string& name, const std::string& param) const;
  const std::vector<double>& column(const std::string& name, const std::string& param) const {
    return columns[column_index(name, param)];
  }
  size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

// Reads `path`; `param` names the parameter in errors (missing file, a non-number,
// a short row, fewer than `min_rows` rows).
CsvFile read_csv_file(const std::string& path, const std::string& param, size_t min_rows = 1);

}  // namespace blocksim::blocks
