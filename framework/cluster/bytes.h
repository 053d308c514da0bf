// Values packed into bytes for the messages between ranks: integers and doubles as
// their bit patterns (a double arrives exactly as it left, so results computed on
// another rank are the same bits), strings with their length.
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/error.h"

namespace blocksim::cluster {

class ByteWriter {
 public:
  template <class T>
  void put(T value) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  void put_doubles(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    for (double x : v) put(x);
  }
  const std::string& bytes() const { return bytes_; }
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    T value;
    need(sizeof value);
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  std::string get_string() {
    auto n = static_cast<size_t>(get<std::uint64_t>());
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::vector<double> get_doubles() {
    auto n = static_cast<size_t>(get<std::uint64_t>());
    std::vector<double> v(n);
    for (auto& x : v) x = get<double>();
    return v;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(size_t n) const {
    if (bytes_.size() - at_ < n) throw IoError("cluster: a message ended early (ranks of different builds?)");
  }
  const std::string& bytes_;
  size_t at_ = 0;
};

}  // namespace blocksim::cluster
