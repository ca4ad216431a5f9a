#pragma once
// Little-endian primitives of the wire format, independent of the host's byte order.
// WireWriter appends to a byte vector; WireReader reads a payload and reports any
// shortfall as a Malformed error that names the stream offset and the field.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bondsim::ipc {

class WireWriter {
 public:
  explicit WireWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u16(std::uint16_t v);
  void u32(std::uint32_t v);
  void u64(std::uint64_t v);
  void f64(double v);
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
  std::uint16_t u16(std::string_view field);
  std::uint32_t u32(std::string_view field);
  std::uint64_t u64(std::string_view field);
  double f64(std::string_view field);
  std::string str(std::string_view field);
  // A count of elements of at least `min_element_bytes` each: checked against what is
  // left in the payload before the caller reserves anything for them.
  std::uint32_t count(std::string_view field, std::size_t min_element_bytes);
  std::size_t remaining() const { return data_.size() - pos_; }
  std::uint64_t offset() const { return base_ + pos_; }
  // Throws unless the whole payload was read.
  void expect_end() const;

 private:
  std::span<const std::uint8_t> take(std::size_t n, std::string_view field);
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
