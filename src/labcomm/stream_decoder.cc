// The stream decoder: framing per version, declarations learnt and checked against
// the caps, samples decoded into each declaration's Value (wire_reader.h reads the
// bytes).

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "labcomm/codec.h"
#include "labcomm/wire_reader.h"

namespace handjog::labcomm {
namespace {

using internal::WireReader;

std::string Hex(std::uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%02x", v);
  return buf;
}

// every fixed-size array in the type has a positive dimension (a signature could
// declare [0] which our Value model reads as variable)
bool ShapeOk(const Type& t) {
  if (t.code == TypeCode::kArray) return ShapeOk(t.element[0]);
  for (const Field& f : t.fields)
    if (!ShapeOk(f.type)) return false;
  return true;
}

// how many Value nodes MakeValue builds for this type (fixed arrays fully, variable
// ones empty), saturating: a declaration of empty structs in huge fixed arrays costs
// no wire bytes but would allocate without bound
std::uint64_t ValueNodes(const Type& t) {
  constexpr std::uint64_t kSaturate = 1ull << 40;
  std::uint64_t n = 1;
  if (t.code == TypeCode::kStruct) {
    for (const Field& f : t.fields) n = std::min(kSaturate, n + ValueNodes(f.type));
  } else if (t.code == TypeCode::kArray) {
    std::uint64_t count = 1;
    for (std::uint32_t d : t.dims) count = d != 0 && count > kSaturate / d ? kSaturate : count * d;
    // MakeValue builds one prototype element even for an empty array, then copies it
    const std::uint64_t each = ValueNodes(t.element[0]);
    n = count != 0 && each > kSaturate / count ? kSaturate : std::min(kSaturate, 1 + each + count * each);
  }
  return n;
}

// how deep a type nests (a primitive 0, an array or struct one more than its parts)
int TypeDepth(const Type& t) {
  int d = 0;
  if (t.code == TypeCode::kArray) d = 1 + TypeDepth(t.element[0]);
  for (const Field& f : t.fields) d = std::max(d, 1 + TypeDepth(f.type));
  if (t.code == TypeCode::kStruct) d = std::max(d, 1);
  return d;
}

// the fewest bytes a value of this type takes (to cap fixed arrays of a declaration)
std::uint64_t MinBytes(Version ver, const Type& t) {
  switch (t.code) {
    case TypeCode::kStruct: {
      std::uint64_t n = 0;
      for (const Field& f : t.fields) n += MinBytes(ver, f.type);
      return n;
    }
    case TypeCode::kArray: {
      std::uint64_t n = 1, var = 0;
      for (std::uint32_t d : t.dims) {
        if (d == 0) {
          ++var;
          n = 0;
        } else {
          n *= d;
        }
        if (n > (1ull << 40)) n = 1ull << 40;
      }
      return var * (ver == Version::k2006 ? 4 : 1) + n * MinBytes(ver, t.element[0]);
    }
    case TypeCode::kString: return ver == Version::k2006 ? 4 : 1;
    default: return static_cast<std::uint64_t>(PrimitiveSize(t.code));
  }
}

}  // namespace

StreamDecoder::StreamDecoder(std::optional<Version> expect, const DecoderLimits& limits)
    : expect_(expect), limits_(limits) {
  buf_.reserve(limits_.max_buffered_bytes);
}

void StreamDecoder::Reset() {
  version_.reset();
  buf_.clear();
  head_ = 0;
  consumed_total_ = 0;
  declared_.clear();
  typedefs_.clear();
  failed_ = false;
  error_.clear();
}

bool StreamDecoder::Feed(const std::uint8_t* data, std::size_t n) noexcept {
  if (failed_) return false;
  // drop consumed bytes first so the buffer never grows past its reservation
  if (head_ > 0) {
    buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(head_));
    head_ = 0;
  }
  if (buf_.size() + n > limits_.max_buffered_bytes) {
    failed_ = true;
    error_ = "byte " + std::to_string(consumed_total_) + ": more than " +
             std::to_string(limits_.max_buffered_bytes) + " bytes pending without a complete packet";
    return false;
  }
  buf_.insert(buf_.end(), data, data + n);
  return true;
}

const SampleDecl* StreamDecoder::Find(std::uint32_t index) const {
  for (const Declared& d : declared_)
    if (d.index == index) return &d.decl;
  return nullptr;
}

StreamDecoder::Declared* StreamDecoder::FindMutable(std::uint32_t index) {
  for (Declared& d : declared_)
    if (d.index == index) return &d;
  return nullptr;
}

const internal::TypeDefEntry* StreamDecoder::FindTypeDef(std::uint32_t index) const {
  for (const internal::TypeDefEntry& t : typedefs_)
    if (t.index == index) return &t;
  return nullptr;
}

std::optional<std::uint32_t> StreamDecoder::IndexOf(const SampleDecl& decl) const {
  for (const Declared& d : declared_)
    if (d.decl.name == decl.name && d.decl.type == decl.type) return d.index;
  return std::nullopt;
}

DecodeStatus StreamDecoder::Fail(std::size_t offset, const std::string& what) {
  failed_ = true;
  error_ = "byte " + std::to_string(offset) + ": " + what;
  return DecodeStatus::kError;
}

bool StreamDecoder::Finish() {
  if (failed_) return false;
  const std::size_t n = buf_.size() - head_;
  if (n == 0 && consumed_total_ == 0) {
    Fail(0, "no bytes (an empty stream is not a LabComm stream)");
    return false;
  }
  if (n == 0) return true;
  // name what was cut: the header, or the packet its tag announces
  std::string what = "a packet";
  if (!version_) {
    what = "the version header";
  } else {
    internal::WireReader c(buf_.data() + head_, buf_.data() + buf_.size(), *version_, limits_);
    const std::uint32_t tag = c.Int();
    if (!c.ok()) {
      what = "a packet's tag";
    } else if (tag == kTagSampleDef) {
      what = "a declaration";
    } else if (*version_ == Version::k2013 && tag == kTag2013TypeDef) {
      what = "a typedef";
    } else if (const Declared* d = FindMutable(tag)) {
      what = "sample " + Hex(tag) + " '" + d->decl.name + "'";
    } else {
      what = "a packet with tag " + Hex(tag);
    }
  }
  Fail(consumed_total_, "the stream ends inside " + what + " (" + std::to_string(n) + " bytes of it)");
  return false;
}

DecodeStatus StreamDecoder::DetectVersion(DecodeEvent* ev) {
  const std::uint8_t* p = buf_.data() + head_;
  const std::size_t n = buf_.size() - head_;
  if (n == 0) return DecodeStatus::kNeedMore;
  Version found;
  std::size_t header = 0;
  if (p[0] == 0x00) {
    // 2006: no header, the stream starts with a declaration (int32 tag 2)
    static const std::uint8_t kDecl2006[4] = {0, 0, 0, 2};
    const std::size_t k = std::min<std::size_t>(n, 4);
    if (std::memcmp(p, kDecl2006, k) != 0)
      return Fail(consumed_total_, "not a LabComm stream (starts 00 but is no 2006 declaration)");
    if (n < 4) return DecodeStatus::kNeedMore;
    found = Version::k2006;
  } else if (p[0] == 0x0b) {
    static const char kMagic[] = "\x0bLabComm2013";
    const std::size_t k = std::min<std::size_t>(n, 12);
    if (std::memcmp(p, kMagic, k) != 0)
      return Fail(consumed_total_, "not a LabComm stream (bad LabComm2013 header)");
    if (n < 12) return DecodeStatus::kNeedMore;
    found = Version::k2013;
    header = 12;
  } else if (p[0] == kTagVersion) {
    WireReader c(p, p + n, Version::k2014, limits_);
    c.Varint();
    const std::uint32_t len = c.Varint();
    if (c.is_short()) return DecodeStatus::kNeedMore;
    if (c.ok() && len > 64) return Fail(consumed_total_, "VERSION packet of " + std::to_string(len) + " bytes");
    std::string s;
    const std::size_t body_start = c.pos();
    if (c.ok() && c.remaining() < len) return DecodeStatus::kNeedMore;
    c.String(&s);
    if (c.bad()) return Fail(consumed_total_, c.message());
    if (c.is_short() || c.pos() != body_start + len)
      return Fail(consumed_total_, "malformed VERSION packet");
    if (s == VersionString(Version::k2014))
      found = Version::k2014;
    else if (s == VersionString(Version::k2014Pre))
      found = Version::k2014Pre;
    else
      return Fail(consumed_total_, "unknown LabComm version \"" + s + "\"");
    header = c.pos();
  } else {
    return Fail(consumed_total_, "not a LabComm stream (first byte " + Hex(p[0]) + ")");
  }
  if (expect_ && *expect_ != found)
    return Fail(consumed_total_, std::string("wrong LabComm version: the peer speaks ") +
                                     VersionName(found) + ", expected " + VersionName(*expect_));
  version_ = found;
  ev->kind = DecodeEvent::Kind::kVersion;
  ev->offset = consumed_total_;
  ev->size = header;
  ev->index = 0;
  ev->tag = kTagVersion;
  ev->decl = nullptr;
  ev->value = nullptr;
  head_ += header;
  consumed_total_ += header;
  return DecodeStatus::kEvent;
}

DecodeStatus StreamDecoder::Next(DecodeEvent* ev) {
  if (failed_) return DecodeStatus::kError;
  if (!version_) return DetectVersion(ev);
  const Version ver = *version_;
  const std::uint8_t* p = buf_.data() + head_;
  const std::size_t n = buf_.size() - head_;
  if (n == 0) return DecodeStatus::kNeedMore;
  const std::size_t at = consumed_total_;
  const bool v2014 = Is2014(ver);

  // framing: 2014 knows the body length up front; 2013/2006 must parse to the end
  WireReader c(p, p + n, ver, limits_);
  const std::uint32_t tag = c.Int();
  std::uint32_t len = 0;
  if (v2014) len = c.Varint();
  if (c.bad()) return Fail(at, c.message());
  if (c.is_short()) return DecodeStatus::kNeedMore;
  if (v2014 && len > limits_.max_packet_bytes)
    return Fail(at, "packet of " + std::to_string(len) + " bytes exceeds the cap of " +
                        std::to_string(limits_.max_packet_bytes));
  const std::size_t head_len = c.pos();
  if (v2014 && c.remaining() < len) return DecodeStatus::kNeedMore;
  // the body cursor: bounded by the length in 2014, by the buffer otherwise
  WireReader b(p + head_len, v2014 ? p + head_len + len : p + n, ver, limits_);
  auto incomplete = [&]() -> DecodeStatus {
    if (b.bad()) return Fail(at, b.message());
    if (v2014) return Fail(at, "packet body of " + std::to_string(len) + " bytes is truncated for tag " + Hex(tag));
    if (n > limits_.max_packet_bytes)
      return Fail(at, "packet exceeds the cap of " + std::to_string(limits_.max_packet_bytes) + " bytes");
    return DecodeStatus::kNeedMore;
  };
  auto consume = [&](std::size_t body) {
    ev->offset = at;
    ev->size = head_len + body;
    ev->tag = tag;
    head_ += head_len + body;
    consumed_total_ += head_len + body;
  };

  // LabComm 2013 has one more declaration: TYPEDEF, which later signatures name
  const bool type_def = ver == Version::k2013 && tag == kTag2013TypeDef;
  if (tag == kTagSampleDef || type_def) {
    const char* what = type_def ? "typedef" : "declaration";
    b.SetTypeDefs(ver == Version::k2013 ? &typedefs_ : nullptr);
    Declared d;
    d.index = b.Int();
    b.String(&d.decl.name);
    std::size_t sig_end = 0;
    if (v2014) {
      const std::uint32_t sig_len = b.Varint();
      sig_end = b.pos() + sig_len;
      if (b.ok() && sig_len > b.remaining()) return Fail(at, "signature length runs past the packet");
    }
    b.Signature(&d.decl.type, 0);
    if (!b.ok()) return incomplete();
    if (v2014 && (b.pos() != sig_end || b.pos() != len))
      return Fail(at, std::string(what) + " of '" + d.decl.name + "' has trailing or missing bytes");
    if (d.index < kFirstUserIndex)
      return Fail(at, std::string(what) + " under reserved index " + Hex(d.index));
    if (!ShapeOk(d.decl.type)) return Fail(at, std::string(what) + " of '" + d.decl.name + "' is malformed");
    if (ValueNodes(d.decl.type) > (1u << 20))
      return Fail(at, std::string(type_def ? "typedef '" : "sample '") + d.decl.name +
                          "' declares more than 1048576 values");
    d.min_bytes = MinBytes(ver, d.decl.type);
    if (d.min_bytes > limits_.max_packet_bytes)
      return Fail(at, std::string(type_def ? "typedef '" : "sample '") + d.decl.name +
                          "' would exceed the packet cap");
    const std::uint32_t index = d.index;
    // samples and typedefs share the index space
    if (type_def ? FindMutable(index) != nullptr : FindTypeDef(index) != nullptr)
      return Fail(at, "index " + Hex(index) + " is already a " + (type_def ? "sample" : "typedef"));
    const std::size_t known = declared_.size() + typedefs_.size();
    if (type_def) {
      if (const internal::TypeDefEntry* old = FindTypeDef(index)) {
        if (!(old->decl.name == d.decl.name && old->decl.type == d.decl.type))
          return Fail(at, "index " + Hex(index) + " redeclared as a different typedef");
      } else {
        if (known >= limits_.max_declarations)
          return Fail(at, "more than " + std::to_string(limits_.max_declarations) + " declarations");
        internal::TypeDefEntry e;
        e.index = index;
        e.nodes = b.type_nodes();
        e.depth = TypeDepth(d.decl.type);
        e.decl = std::move(d.decl);
        typedefs_.push_back(std::move(e));
      }
      consume(b.pos());
      ev->kind = DecodeEvent::Kind::kTypeDef;
      ev->index = index;
      ev->decl = &FindTypeDef(index)->decl;
      ev->value = nullptr;
      return DecodeStatus::kEvent;
    }
    if (const Declared* old = FindMutable(index)) {
      if (!(old->decl.name == d.decl.name && old->decl.type == d.decl.type))
        return Fail(at, "index " + Hex(index) + " redeclared as a different sample");
    } else {
      if (known >= limits_.max_declarations)
        return Fail(at, "more than " + std::to_string(limits_.max_declarations) + " declarations");
      d.value = MakeValue(d.decl.type);
      declared_.push_back(std::move(d));
    }
    consume(b.pos());
    ev->kind = DecodeEvent::Kind::kDeclaration;
    ev->index = index;
    ev->decl = &FindMutable(index)->decl;
    ev->value = nullptr;
    return DecodeStatus::kEvent;
  }
  if (tag >= kFirstUserIndex) {
    Declared* d = FindMutable(tag);
    if (!d && FindTypeDef(tag))
      return Fail(at, "data under index " + Hex(tag) + ", which is a typedef, not a sample");
    if (!d) return Fail(at, "sample with unknown index " + Hex(tag) + " (never declared)");
    if (v2014 && len < d->min_bytes)
      return Fail(at, "sample '" + d->decl.name + "' of " + std::to_string(len) + " bytes is too short");
    b.Data(d->decl.type, &d->value);
    if (!b.ok()) return incomplete();
    if (v2014 && b.pos() != len)
      return Fail(at, "sample '" + d->decl.name + "' has " + std::to_string(len - b.pos()) + " trailing bytes");
    consume(b.pos());
    ev->kind = DecodeEvent::Kind::kSample;
    ev->index = tag;
    ev->decl = &d->decl;
    ev->value = &d->value;
    return DecodeStatus::kEvent;
  }
  if (!v2014) return Fail(at, "unknown tag " + Hex(tag) + " (LabComm " + VersionName(ver) + " cannot skip it)");
  if (tag == kTagVersion) return Fail(at, "VERSION packet after the start of the stream");
  // SAMPLE_REF, TYPE_DEF, TYPE_BINDING, PRAGMA and unknown tags: skipped by length
  consume(len);
  ev->kind = DecodeEvent::Kind::kSkipped;
  ev->index = 0;
  ev->decl = nullptr;
  ev->value = nullptr;
  return DecodeStatus::kEvent;
}

}  // namespace handjog::labcomm
