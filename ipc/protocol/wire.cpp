#include "ipc/protocol/wire.h"

#include <bit>
#include <cstdio>
#include <cstring>

#include "ipc/protocol/error.h"
#include "ipc/protocol/messages.h"

namespace bondsim::ipc {


void WireWriter::str(std::string_view s, std::string_view field) {
  if (s.size() > kMaxStringBytes) {
    throw Error(Error::Kind::Usage, std::string(field) + " is " + std::to_string(s.size()) +
                                        " bytes long, expected at most " +
                                        std::to_string(kMaxStringBytes));
  }
  if (!is_utf8(s)) {
    throw Error(Error::Kind::Usage, std::string(field) + " is not valid UTF-8 text");
  }
  u16(static_cast<std::uint16_t>(s.size()));
  out_.insert(out_.end(), s.begin(), s.end());
}

void WireWriter::bytes(std::span<const std::uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }

void WireWriter::patch_u32(std::size_t at, std::uint32_t v) {
  for (std::size_t i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(v >> (8 * i));
}

void WireReader::short_payload(std::size_t n, std::string_view field) const {
  throw_malformed(offset(),
                  std::string(frame_) + " payload with only " + std::to_string(remaining()) + " bytes left for its " +
                      std::string(field),
                  std::to_string(n) + " bytes (the length field disagrees with the content)");
}

std::string WireReader::str(std::string_view field) {
  const std::uint64_t at = offset();
  const std::uint16_t n = u16(field);
  // Reported where the string begins, at its length, like a bad count and bad UTF-8.
  if (remaining() < n) {
    throw_malformed(at,
                    std::string(frame_) + " " + std::string(field) + " of " + std::to_string(n) +
                        " bytes, but only " + std::to_string(remaining()) + " are left in the payload",
                    "a string within the payload (the length field disagrees with the content)");
  }
  const std::uint8_t* b = take(n, field);
  std::string s(b, b + n);
  if (!is_utf8(s)) {
    throw_malformed(at, std::string(frame_) + " " + std::string(field) + " that is not UTF-8 (" +
                            show_bytes({b, std::min<std::size_t>(n, 16)}) + ")",
                    "UTF-8 text");
  }
  return s;
}

std::uint32_t WireReader::count(std::string_view field, std::size_t min_element_bytes) {
  const std::uint64_t at = offset();
  const std::uint32_t n = u32(field);
  // 64-bit product: n < 2^32 and min_element_bytes is small, so no overflow.
  const std::uint64_t need = std::uint64_t{n} * min_element_bytes;
  if (need > remaining()) {
    throw_malformed(at,
                    std::string(frame_) + " " + std::string(field) + " " + std::to_string(n) +
                        " that needs at least " + std::to_string(need) + " bytes, but only " +
                        std::to_string(remaining()) + " are left in the payload",
                    "a count consistent with the frame length");
  }
  return n;
}

void WireReader::expect_end() const {
  if (remaining() != 0) {
    throw_malformed(offset(),
                    std::to_string(remaining()) + " trailing bytes after the " + std::string(frame_) +
                        " payload's last field",
                    "the payload to end there (its length field disagrees with its content)");
  }
}

bool is_utf8(std::string_view s) {
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0;
    if ((c & 0xE0) == 0xC0) {
      len = 2;
      cp = c & 0x1Fu;
    } else if ((c & 0xF0) == 0xE0) {
      len = 3;
      cp = c & 0x0Fu;
    } else if ((c & 0xF8) == 0xF0) {
      len = 4;
      cp = c & 0x07u;
    } else {
      return false;
    }
    if (i + len > n) return false;
    for (std::size_t k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3Fu);
    }
    static constexpr std::uint32_t kMinForLength[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMinForLength[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += len;
  }
  return true;
}

void throw_malformed(std::uint64_t offset, const std::string& found, const std::string& expected) {
  throw Error(Error::Kind::Malformed,
              "byte " + std::to_string(offset) + ": error: " + found + ", expected " + expected);
}

std::string show_bytes(std::span<const std::uint8_t> b) {
  std::string hex, text;
  for (std::size_t i = 0; i < b.size(); ++i) {
    char h[4];
    std::snprintf(h, sizeof h, "%02x", b[i]);
    if (i) hex += ' ';
    hex += h;
    text += (b[i] >= 0x20 && b[i] < 0x7F) ? static_cast<char>(b[i]) : '.';
  }
  return hex + " ('" + text + "')";
}

}  // namespace bondsim::ipc
