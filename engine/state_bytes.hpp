#pragma once
// The byte format of saved engine state (continuation states, checkpoints): values as their
// in-memory bytes, vectors and matrices prefixed with their sizes. Both ends are this build,
// so no byte order or padding is converted; the file formats above check that they are.
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "types.hpp"

namespace granudamp {

// Plain values: copied as bytes. Eigen's fixed-size vectors are not trivially copyable by the
// standard's rule (they declare copy operations) but own no memory, which is what matters.
template <class T>
inline constexpr bool kPlainBytes =
    std::is_trivially_destructible_v<T> && std::is_standard_layout_v<T>;

class ByteWriter {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(kPlainBytes<T>);
    append(&v, sizeof v);
  }
  template <class T>
  void values(const std::vector<T>& v) {
    static_assert(kPlainBytes<T>);
    value(static_cast<std::uint64_t>(v.size()));
    append(v.data(), sizeof(T) * v.size());
  }
  template <class Matrix>
  void matrix(const Matrix& m) {
    value(static_cast<std::int64_t>(m.rows()));
    value(static_cast<std::int64_t>(m.cols()));
    append(m.data(), sizeof(typename Matrix::Scalar) * static_cast<std::size_t>(m.size()));
  }
  void bytes(std::span<const unsigned char> b) {
    value(static_cast<std::uint64_t>(b.size()));
    append(b.data(), b.size());
  }

  const std::vector<unsigned char>& data() const { return data_; }
  std::vector<unsigned char> take() { return std::move(data_); }

 private:
  void append(const void* p, std::size_t size) {
    if (size == 0) return;
    const std::size_t at = data_.size();
    data_.resize(at + size);
    std::memcpy(data_.data() + at, p, size);
  }
  std::vector<unsigned char> data_;
};

// Reads what a ByteWriter wrote, in the same order. A short or inconsistent buffer throws
// std::invalid_argument naming `what`.
class ByteReader {
 public:
  ByteReader(std::span<const unsigned char> bytes, std::string what)
      : bytes_(bytes), what_(std::move(what)) {}

  template <class T>
  T value() {
    static_assert(kPlainBytes<T>);
    T v;
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  void values(std::vector<T>& v) {
    const std::uint64_t size = value<std::uint64_t>();
    if (size > remaining() / sizeof(T)) fail("truncated");
    v.resize(size);
    take(v.data(), sizeof(T) * size);
  }
  // Into a matrix of the shape it was written with; a fixed row count must match.
  template <class Matrix>
  void matrix(Matrix& m) {
    const auto rows = value<std::int64_t>(), cols = value<std::int64_t>();
    if (rows < 0 || cols < 0 || (Matrix::RowsAtCompileTime > 0 && rows != m.rows())) {
      fail("holds a matrix of the wrong shape");
    }
    const auto count = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    if (count > remaining() / sizeof(typename Matrix::Scalar)) fail("truncated");
    m.resize(rows, cols);
    take(m.data(), sizeof(typename Matrix::Scalar) * count);
  }
  std::span<const unsigned char> bytes() {
    const std::uint64_t size = value<std::uint64_t>();
    if (size > remaining()) fail("truncated");
    const std::span<const unsigned char> out = bytes_.subspan(at_, size);
    at_ += size;
    return out;
  }
  void expectEnd() const {
    if (at_ != bytes_.size()) fail("has bytes past its end");
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument(what_ + " " + why);
  }

 private:
  std::size_t remaining() const { return bytes_.size() - at_; }
  void take(void* p, std::size_t size) {
    if (size == 0) return;  // an empty vector's data() may be null, which memcpy may not take
    if (size > remaining()) fail("truncated");
    std::memcpy(p, bytes_.data() + at_, size);
    at_ += size;
  }
  std::span<const unsigned char> bytes_;
  std::string what_;
  std::size_t at_ = 0;
};

}  // namespace granudamp
