#pragma once
// Little-endian primitives of the wire format, independent of the host's byte order.
// WireWriter appends to a byte vector; WireReader reads a payload and reports any
// shortfall as a Malformed error that names the stream offset and the field.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bondsim::ipc {

// Fixed-size fields are inline: they are the whole cost of a STATE or PROBE frame.
namespace wire_detail {
template <class T>
inline void put_le(std::vector<std::uint8_t>& out, T v) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(out.data() + at, &v, sizeof(T));
  } else {
    for (std::size_t i = 0; i < sizeof(T); ++i) out[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
  }
}
template <class T>
inline T get_le(const std::uint8_t* p) {
  T v;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&v, p, sizeof(T));
  } else {
    v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) v = static_cast<T>(v | (static_cast<T>(p[i]) << (8 * i)));
  }
  return v;
}
}  // namespace wire_detail

class WireWriter {
 public:
  explicit WireWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u16(std::uint16_t v) { wire_detail::put_le(out_, v); }
  void u32(std::uint32_t v) { wire_detail::put_le(out_, v); }
  void u64(std::uint64_t v) { wire_detail::put_le(out_, v); }
  void f64(double v) { wire_detail::put_le(out_, std::bit_cast<std::uint64_t>(v)); }
  void reserve(std::size_t more) { out_.reserve(out_.size() + more); }
  // u16 byte count then the bytes; throws Error(Usage) above kMaxStringBytes or if
  // the text is not UTF-8 (a peer would reject it).
  void str(std::string_view s, std::string_view field);
  void bytes(std::span<const std::uint8_t> b);
  std::size_t size() const { return out_.size(); }
  void patch_u32(std::size_t at, std::uint32_t v);

 private:
  std::vector<std::uint8_t>& out_;
};

class WireReader {
 public:
  // `base` is the stream offset of data[0], used in error messages only.
  WireReader(std::span<const std::uint8_t> data, std::uint64_t base, std::string_view frame)
      : data_(data), base_(base), frame_(frame) {}
  std::uint16_t u16(std::string_view field) { return wire_detail::get_le<std::uint16_t>(take(2, field)); }
  std::uint32_t u32(std::string_view field) { return wire_detail::get_le<std::uint32_t>(take(4, field)); }
  std::uint64_t u64(std::string_view field) { return wire_detail::get_le<std::uint64_t>(take(8, field)); }
  double f64(std::string_view field) { return std::bit_cast<double>(u64(field)); }
  std::string str(std::string_view field);
  // A count of elements of at least `min_element_bytes` each: checked against what is
  // left in the payload before the caller reserves anything for them.
  std::uint32_t count(std::string_view field, std::size_t min_element_bytes);
  std::size_t remaining() const { return data_.size() - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  // Throws unless the whole payload was read.
  void expect_end() const;

 private:
  const std::uint8_t* take(std::size_t n, std::string_view field) {
    if (remaining() < n) short_payload(n, field);
    const std::uint8_t* p = data_.data() + pos_;
    pos_ += n;
    return p;
  }
  [[noreturn]] void short_payload(std::size_t n, std::string_view field) const;
  std::span<const std::uint8_t> data_;
  std::size_t pos_ = 0;
  std::uint64_t base_;
  std::string_view frame_;
};

// Strict UTF-8 (no overlongs, no surrogates, nothing above U+10FFFF).
bool is_utf8(std::string_view s);

// The message text of every decode error: "byte N: error: <found>, expected <what>".
[[noreturn]] void throw_malformed(std::uint64_t offset, const std::string& found,
                                  const std::string& expected);

// Printable form of untrusted bytes for messages: "42 53 49 4d ('BSIM')".
std::string show_bytes(std::span<const std::uint8_t> b);

}  // namespace bondsim::ipc
