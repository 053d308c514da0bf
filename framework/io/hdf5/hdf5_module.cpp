// The HDF5 writer module (framework/io/hdf5_row_writer.h says what it writes):
// libhdf5 and its dependencies (libcurl, GnuTLS, ...) are loaded only with it.
#include "framework/io/hdf5_row_writer.h"

#include <hdf5.h>

#include <algorithm>
#include <utility>

#include "framework/error.h"
#include "framework/module_entry.h"

namespace blocksim {
namespace {

// One HDF5 identifier, closed by its own close function when it goes.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(closer_, other.closer_);
    return *this;
  }
  ~Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t get() const { return id_; }
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }  // the caller closes it

 private:
  hid_t id_ = H5I_INVALID_HID;
  herr_t (*closer_)(hid_t) = nullptr;
};

constexpr hsize_t kChunkValues = 65536;

class Hdf5RowWriter : public RunFileWriter {
 public:
  explicit Hdf5RowWriter(std::string path) : path_(std::move(path)) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors come back as return codes, reported by us
    file_ = Handle(check(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create"), H5Fclose);
  }

  void begin(const std::vector<std::string>& columns, const std::vector<std::string>& units) override {
    for (std::size_t c = 0; c < columns.size(); ++c) add_column(columns[c], c < units.size() ? units[c] : "");
    column_.reserve(RowBuffer::kRows);
  }

  void write(const double* rows, std::size_t count) override {
    const std::size_t width = datasets_.size();
    const hsize_t start = rows_, extent = rows_ + count, n = count;
    Handle memory(H5Screate_simple(1, &n, nullptr), H5Sclose);
    for (std::size_t c = 0; c < width; ++c) {
      column_.resize(count);
      for (std::size_t r = 0; r < count; ++r) column_[r] = rows[r * width + c];
      const hid_t ds = datasets_[c].get();
      check(H5Dset_extent(ds, &extent), "extend");
      Handle space(check(H5Dget_space(ds), "extend"), H5Sclose);
      check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &n, nullptr), "select");
      check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, column_.data()), "write");
    }
    rows_ = extent;
  }

  void close(const FileAttributes& attributes) override {
    Handle root(check(H5Gopen2(file_.get(), "/", H5P_DEFAULT), "open the root of"), H5Gclose);
    for (const auto& [name, value] : attributes) text_attribute(root.get(), name, value);
    root.reset();
    datasets_.clear();
    check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush");
    check(H5Fclose(file_.release()), "close");  // closed once, here, where its failure can be reported
  }

 private:
  template <typename T>
  T check(T status, const char* what) const {
    if (status < 0) throw IoError("cannot " + std::string(what) + " the HDF5 file '" + path_ + "' (is the disk full?)");
    return status;
  }

  void add_column(const std::string& column, const std::string& unit) {
    std::string name = column;
    std::replace(name.begin(), name.end(), '/', '.');  // a '/' would make groups
    const hsize_t empty = 0, unlimited = H5S_UNLIMITED, chunk = kChunkValues;
    Handle space(check(H5Screate_simple(1, &empty, &unlimited), "describe"), H5Sclose);
    Handle props(check(H5Pcreate(H5P_DATASET_CREATE), "describe"), H5Pclose);
    check(H5Pset_chunk(props.get(), 1, &chunk), "describe");
    check(H5Pset_shuffle(props.get()), "describe");  // bytes of like significance together: deflate finds more
    check(H5Pset_deflate(props.get(), 1), "describe");
    hid_t ds = check(H5Dcreate2(file_.get(), name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, props.get(),
                                H5P_DEFAULT),
                     "add a dataset to");
    datasets_.emplace_back(ds, H5Dclose);
    text_attribute(ds, "unit", unit);
    if (name != column) text_attribute(ds, "name", column);
  }

  // A variable-length UTF-8 string attribute (h5py reads it as str).
  void text_attribute(hid_t owner, const std::string& name, const std::string& value) const {
    Handle type(check(H5Tcopy(H5T_C_S1), "describe"), H5Tclose);
    check(H5Tset_size(type.get(), H5T_VARIABLE), "describe");
    check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "describe");
    Handle space(check(H5Screate(H5S_SCALAR), "describe"), H5Sclose);
    Handle attribute(
        check(H5Acreate2(owner, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), "add an attribute to"),
        H5Aclose);
    const char* text = value.c_str();
    check(H5Awrite(attribute.get(), type.get(), &text), "write an attribute to");
  }

  std::string path_;
  Handle file_;
  std::vector<Handle> datasets_;
  std::vector<double> column_;
  hsize_t rows_ = 0;
};

std::unique_ptr<RunFileWriter> open_hdf5_row_writer(const std::string& path) {
  return std::make_unique<Hdf5RowWriter>(path);
}

constexpr Hdf5WriterModule kHdf5Module{open_hdf5_row_writer};

}  // namespace
}  // namespace blocksim

BLOCKSIM_DEFINE_MODULE(hdf5, blocksim::kHdf5Module)
