#pragma once
// The wire reader of the stream decoder: big-endian integers, varints, strings,
// signatures and sample data read from a byte range of one LabComm version, bounded
// by the decoder's caps. Internal to labcomm (stream_decoder.cc).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "labcomm/codec.h"
#include "labcomm/types.h"

namespace handjog::labcomm::internal {


// Reads from [p, end); a read past the end sets `short_`, a malformed value sets
// `bad_` with a message. Callers check ok() at block ends.
class WireReader {
 public:
  WireReader(const std::uint8_t* p, const std::uint8_t* end, Version v, const DecoderLimits& lim)
      : begin_(p), p_(p), end_(end), v2006_(v == Version::k2006), lim_(lim) {}

  // The typedefs a signature may refer to (2013); none unless set.
  void SetTypeDefs(const std::vector<TypeDefEntry>* defs) { typedefs_ = defs; }
  // Type nodes the signatures read so far expand to (typedef references counted whole).
  std::size_t type_nodes() const { return type_nodes_; }

  bool ok() const { return !short_ && !bad_; }
  bool is_short() const { return short_ && !bad_; }
  bool bad() const { return bad_; }
  const std::string& message() const { return message_; }
  std::size_t pos() const { return static_cast<std::size_t>(p_ - begin_); }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - p_); }

  void Bad(const std::string& m) {
    if (!bad_) {
      bad_ = true;
      message_ = m;
    }
  }

  bool Bytes(std::size_t n, const std::uint8_t** out) {
    if (!ok()) return false;
    if (remaining() < n) {
      short_ = true;
      return false;
    }
    *out = p_;
    p_ += n;
    return true;
  }

  std::uint64_t Big(int n) {
    const std::uint8_t* b = nullptr;
    if (!Bytes(static_cast<std::size_t>(n), &b)) return 0;
    std::uint64_t v = 0;
    for (int i = 0; i < n; ++i) v = (v << 8) | b[i];
    return v;
  }

  std::uint32_t Varint() {
    std::uint32_t v = 0;
    for (int i = 0; i < 5; ++i) {
      const std::uint8_t* b = nullptr;
      if (!Bytes(1, &b)) return 0;
      if (i == 4 && (v >> 25) != 0) {
        Bad("varint overflows 32 bits");
        return 0;
      }
      v = (v << 7) | (*b & 0x7fu);
      if (!(*b & 0x80)) return v;
    }
    Bad("varint longer than 5 bytes");
    return 0;
  }

  // a protocol integer: varint, or int32 for 2006
  std::uint32_t Int() { return v2006_ ? static_cast<std::uint32_t>(Big(4)) : Varint(); }

  // A protocol string (length, bytes) within max_string_bytes.
  bool String(std::string* s);
  // A signature, nested at most max_depth deep, within the caps on dims, fields and
  // type nodes; a type code naming a typedef (SetTypeDefs) is replaced by its type.
  bool Signature(Type* t, int depth);
  // A value of type t into v (v has t's shape from MakeValue; variable arrays are
  // resized, reusing their storage once they have been seen at that size).
  bool Data(const Type& t, Value* v);

 private:
  const std::uint8_t* begin_;
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  bool v2006_;
  const DecoderLimits& lim_;
  const std::vector<TypeDefEntry>* typedefs_ = nullptr;
  std::size_t type_nodes_ = 0;
  bool short_ = false;
  bool bad_ = false;
  std::string message_;
};

}  // namespace handjog::labcomm::internal
