// The MAT writer module (framework/io/mat_row_writer.h says what it writes): matio
// (and the libhdf5 of its v7.3 files) are loaded only with it.
#include "framework/io/mat_row_writer.h"

#include <matio.h>

#include <cctype>
#include <vector>

#include "framework/error.h"
#include "framework/module_entry.h"

namespace blocksim {

namespace {

std::string matlab_name(const std::string& column) {
  std::string name;
  for (unsigned char ch : column) name += std::isalnum(ch) ? static_cast<char>(ch) : '_';
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name.front()))) name = "v_" + name;
  return name.substr(0, 63);  // MATLAB's longest name
}

// A matvar_t that does not own its data (MAT_F_DONT_COPY_DATA), freed when it goes.
struct MatVar {
  matvar_t* var;
  explicit MatVar(matvar_t* v) : var(v) {}
  MatVar(const MatVar&) = delete;
  MatVar& operator=(const MatVar&) = delete;
  ~MatVar() {
    if (var) Mat_VarFree(var);
  }
};

class MatRowWriter : public RunFileWriter {
 public:
  MatRowWriter(std::string path, std::size_t expected_rows) : path_(std::move(path)), expected_rows_(expected_rows) {}
  ~MatRowWriter() override {
    if (mat_) Mat_Close(mat_);
  }

  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override {
    columns_ = columns;
    units_ = units;
    for (const auto& c : columns) names_.push_back(matlab_name(c));
    streamed_ = expected_rows_ * columns.size() * sizeof(double) > kMaxMatV5Bytes;
    open(streamed_ ? MAT_FT_MAT73 : MAT_FT_MAT5);
    gathered_.resize(streamed_ ? 0 : columns.size());
  }

  void write(const double* rows, std::size_t count) override {
    const std::size_t width = columns_.size();
    std::vector<double> column(count);
    for (std::size_t c = 0; c < width; ++c) {
      for (std::size_t r = 0; r < count; ++r) column[r] = rows[r * width + c];
      if (streamed_) append(names_[c], column);
      else gathered_[c].insert(gathered_[c].end(), column.begin(), column.end());
    }
  }

  void close(const FileAttributes& attributes) override {
    if (!streamed_)
      for (std::size_t c = 0; c < columns_.size(); ++c) write_column(names_[c], gathered_[c]);
    write_units();
    for (const auto& [name, value] : attributes) write_text(matlab_name(name), value);
    mat_t* mat = mat_;
    mat_ = nullptr;
    if (Mat_Close(mat) != 0) fail("close");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw IoError("cannot " + what + " the MATLAB file '" + path_ + "' (is the disk full?)");
  }

  void open(mat_ft version) {
    mat_ = Mat_CreateVer(path_.c_str(), nullptr, version);
    if (!mat_) fail("create");
  }

  void append(const std::string& name, std::vector<double>& column) {
    std::size_t dims[2] = {column.size(), 1};
    MatVar v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), MAT_F_DONT_COPY_DATA));
    if (!v.var || Mat_VarWriteAppend(mat_, v.var, MAT_COMPRESSION_ZLIB, 1) != 0) fail("write '" + name + "' to");
  }

  void write_column(const std::string& name, std::vector<double>& column) {
    std::size_t dims[2] = {column.size(), 1};
    MatVar v(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), MAT_F_DONT_COPY_DATA));
    if (!v.var || Mat_VarWrite(mat_, v.var, MAT_COMPRESSION_ZLIB) != 0) fail("write '" + name + "' to");
  }

  static matvar_t* text_var(const std::string& name, const std::string& text) {
    std::size_t dims[2] = {1, text.size()};
    // matio copies the text (no DONT_COPY flag), so the variable owns what it frees.
    return Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(text.data()), 0);
  }

  void write_text(const std::string& name, const std::string& text) {
    MatVar v(text_var(name, text));
    if (!v.var || Mat_VarWrite(mat_, v.var, MAT_COMPRESSION_NONE) != 0) fail("write '" + name + "' to");
  }

  // struct units: one field per column, its unit as text.
  void write_units() {
    std::vector<const char*> fields;
    for (const auto& n : names_) fields.push_back(n.c_str());
    fields.push_back(nullptr);
    std::size_t dims[2] = {1, 1};
    MatVar s(Mat_VarCreateStruct2("units", 2, dims, fields.data()));
    if (!s.var) fail("write 'units' to");
    for (std::size_t c = 0; c < names_.size(); ++c)
      Mat_VarSetStructFieldByName(s.var, names_[c].c_str(), 0, text_var(names_[c], c < units_.size() ? units_[c] : ""));
    if (Mat_VarWrite(mat_, s.var, MAT_COMPRESSION_NONE) != 0) fail("write 'units' to");
  }

  std::string path_;
  std::size_t expected_rows_;
  mat_t* mat_ = nullptr;
  bool streamed_ = false;
  std::vector<std::string> columns_, units_, names_;
  std::vector<std::vector<double>> gathered_;  // v5: the columns until close
};

std::unique_ptr<RunFileWriter> open_mat_row_writer(const std::string& path, std::size_t expected_rows) {
  return std::make_unique<MatRowWriter>(path, expected_rows);
}

constexpr MatWriterModule kMatModule{open_mat_row_writer};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(mat, blocksim::kMatModule)
