#include "labcomm/codec.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace handjog::labcomm {

const char* VersionName(Version v) {
  switch (v) {
    case Version::k2006: return "2006";
    case Version::k2013: return "2013";
    case Version::k2014Pre: return "2014-pre";
    case Version::k2014: return "2014";
  }
  return "?";
}

std::optional<Version> ParseVersionName(const std::string& name) {
  for (Version v : {Version::k2006, Version::k2013, Version::k2014Pre, Version::k2014})
    if (name == VersionName(v)) return v;
  return std::nullopt;
}

const char* VersionString(Version v) {
  switch (v) {
    case Version::k2006: return "";
    case Version::k2013: return "LabComm2013";
    case Version::k2014Pre: return "LabComm2014";
    case Version::k2014: return "LabComm2014.v1";
  }
  return "";
}

namespace {

bool Is2014(Version v) { return v == Version::k2014 || v == Version::k2014Pre; }

void PutBig(std::uint64_t v, int bytes, std::vector<std::uint8_t>* out) noexcept {
  for (int i = bytes - 1; i >= 0; --i) out->push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

std::uint64_t RealBits(TypeCode code, double x) noexcept {
  if (code == TypeCode::kFloat) {
    const float f = static_cast<float>(x);
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
  }
  std::uint64_t u;
  std::memcpy(&u, &x, 8);
  return u;
}

// the number of elements an array value must hold, or -1 for a shape mismatch
long long ArrayCount(const Type& t, const Value& v) noexcept {
  if (v.dims.size() != t.dims.size()) return -1;
  long long n = 1;
  for (std::size_t i = 0; i < t.dims.size(); ++i) {
    if (t.dims[i] != 0 && v.dims[i] != t.dims[i]) return -1;
    n *= v.dims[i];
    if (n > (1ll << 31)) return -1;
  }
  return n == static_cast<long long>(v.items.size()) ? n : -1;
}

// bytes of one value on the wire, or -1 if the value does not fit the type
long long DataSize(Version ver, const Type& t, const Value& v) noexcept {
  const bool v2006 = ver == Version::k2006;
  switch (t.code) {
    case TypeCode::kStruct: {
      if (v.items.size() != t.fields.size()) return -1;
      long long n = 0;
      for (std::size_t i = 0; i < t.fields.size(); ++i) {
        const long long s = DataSize(ver, t.fields[i].type, v.items[i]);
        if (s < 0) return -1;
        n += s;
      }
      return n;
    }
    case TypeCode::kArray: {
      const long long count = ArrayCount(t, v);
      if (count < 0) return -1;
      long long n = 0;
      for (std::size_t i = 0; i < t.dims.size(); ++i)
        if (t.dims[i] == 0) n += v2006 ? 4 : static_cast<long long>(VarintSize(v.dims[i]));
      for (const Value& e : v.items) {
        const long long s = DataSize(ver, t.element[0], e);
        if (s < 0) return -1;
        n += s;
      }
      return n;
    }
    case TypeCode::kString: {
      const auto len = static_cast<std::uint32_t>(v.text.size());
      return (v2006 ? 4 : static_cast<long long>(VarintSize(len))) + len;
    }
    default: {
      const int s = PrimitiveSize(t.code);
      return s > 0 ? s : -1;
    }
  }
}

class Writer {
 public:
  Writer(const Encoder& e, std::vector<std::uint8_t>* out) : e_(e), out_(out) {}
  void Data(const Type& t, const Value& v) noexcept {
    switch (t.code) {
      case TypeCode::kStruct:
        for (std::size_t i = 0; i < t.fields.size(); ++i) Data(t.fields[i].type, v.items[i]);
        return;
      case TypeCode::kArray:
        for (std::size_t i = 0; i < t.dims.size(); ++i)
          if (t.dims[i] == 0) e_.Int(v.dims[i], out_);
        for (const Value& x : v.items) Data(t.element[0], x);
        return;
      case TypeCode::kString: e_.String(v.text, out_); return;
      case TypeCode::kBoolean: out_->push_back(v.integer ? 1 : 0); return;
      case TypeCode::kFloat:
      case TypeCode::kDouble:
        PutBig(RealBits(t.code, v.real), PrimitiveSize(t.code), out_);
        return;
      default:
        PutBig(static_cast<std::uint64_t>(v.integer), PrimitiveSize(t.code), out_);
        return;
    }
  }

 private:
  const Encoder& e_;
  std::vector<std::uint8_t>* out_;
};

}  // namespace

std::size_t VarintSize(std::uint32_t v) noexcept {
  std::size_t n = 1;
  while (v >>= 7) ++n;
  return n;
}

void AppendVarint(std::uint32_t v, std::vector<std::uint8_t>* out) noexcept {
  // most significant 7-bit group first, continuation bit on all but the last
  const std::size_t n = VarintSize(v);
  for (std::size_t i = n; i-- > 0;) {
    const auto group = static_cast<std::uint8_t>((v >> (7 * i)) & 0x7f);
    out->push_back(i ? static_cast<std::uint8_t>(group | 0x80) : group);
  }
}

void Encoder::Int(std::uint32_t v, std::vector<std::uint8_t>* out) const noexcept {
  if (version_ == Version::k2006)
    PutBig(v, 4, out);
  else
    AppendVarint(v, out);
}

void Encoder::String(const std::string& s, std::vector<std::uint8_t>* out) const noexcept {
  Int(static_cast<std::uint32_t>(s.size()), out);
  out->insert(out->end(), s.begin(), s.end());
}

void Encoder::Signature(const Type& t, std::vector<std::uint8_t>* out) const {
  Int(static_cast<std::uint32_t>(t.code), out);
  if (t.code == TypeCode::kArray) {
    Int(static_cast<std::uint32_t>(t.dims.size()), out);
    for (std::uint32_t d : t.dims) Int(d, out);
    Signature(t.element[0], out);
  } else if (t.code == TypeCode::kStruct) {
    Int(static_cast<std::uint32_t>(t.fields.size()), out);
    for (const Field& f : t.fields) {
      String(f.name, out);
      Signature(f.type, out);
    }
  }
}

void Encoder::Header(std::vector<std::uint8_t>* out) const {
  if (version_ == Version::k2006) return;
  const std::string s = VersionString(version_);
  if (version_ == Version::k2013) {
    String(s, out);
    return;
  }
  AppendVarint(kTagVersion, out);
  AppendVarint(static_cast<std::uint32_t>(VarintSize(static_cast<std::uint32_t>(s.size())) + s.size()), out);
  String(s, out);
}

void Encoder::Declare(std::uint32_t index, const SampleDecl& decl,
                      std::vector<std::uint8_t>* out) const {
  if (!Is2014(version_)) {
    Int(kTagSampleDef, out);
    Int(index, out);
    String(decl.name, out);
    Signature(decl.type, out);
    return;
  }
  std::vector<std::uint8_t> sig;
  Signature(decl.type, &sig);
  std::vector<std::uint8_t> body;
  AppendVarint(index, &body);
  String(decl.name, &body);
  AppendVarint(static_cast<std::uint32_t>(sig.size()), &body);
  body.insert(body.end(), sig.begin(), sig.end());
  AppendVarint(kTagSampleDef, out);
  AppendVarint(static_cast<std::uint32_t>(body.size()), out);
  out->insert(out->end(), body.begin(), body.end());
  if (type_bindings_) {
    std::vector<std::uint8_t> binding;
    AppendVarint(index, &binding);
    AppendVarint(0, &binding);
    AppendVarint(kTagTypeBinding, out);
    AppendVarint(static_cast<std::uint32_t>(binding.size()), out);
    out->insert(out->end(), binding.begin(), binding.end());
  }
}

bool Encoder::Sample(std::uint32_t index, const Type& type, const Value& value,
                     std::vector<std::uint8_t>* out) const noexcept {
  const long long size = DataSize(version_, type, value);
  if (size < 0 || size > 0xffffffffll) return false;
  Int(index, out);
  if (Is2014(version_)) AppendVarint(static_cast<std::uint32_t>(size), out);
  Writer(*this, out).Data(type, value);
  return true;
}

// ---------------------------------------------------------------------------
// decoding

namespace {

// Reads from [p, end); a read past the end sets `short_`, a malformed value sets
// `bad_` with a message. Callers check ok() at block ends.
class Cursor {
 public:
  Cursor(const std::uint8_t* p, const std::uint8_t* end, Version v, const DecoderLimits& lim)
      : begin_(p), p_(p), end_(end), v2006_(v == Version::k2006), lim_(lim) {}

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

  bool String(std::string* s) {
    const std::uint32_t n = Int();
    if (!ok()) return false;
    if (n > lim_.max_string_bytes) {
      Bad("string of " + std::to_string(n) + " bytes exceeds the cap of " +
          std::to_string(lim_.max_string_bytes));
      return false;
    }
    const std::uint8_t* b = nullptr;
    if (!Bytes(n, &b)) return false;
    s->assign(reinterpret_cast<const char*>(b), n);
    return true;
  }

  bool Signature(Type* t, int depth) {
    if (depth > lim_.max_depth) {
      Bad("signature nested deeper than " + std::to_string(lim_.max_depth));
      return false;
    }
    const std::uint32_t code = Int();
    if (!ok()) return false;
    if (IsPrimitive(code)) {
      t->code = static_cast<TypeCode>(code);
      return true;
    }
    if (code == static_cast<std::uint32_t>(TypeCode::kArray)) {
      t->code = TypeCode::kArray;
      const std::uint32_t nd = Int();
      if (!ok()) return false;
      if (nd == 0 || nd > lim_.max_dims) {
        Bad("array with " + std::to_string(nd) + " dimensions (1.." + std::to_string(lim_.max_dims) + " allowed)");
        return false;
      }
      t->dims.resize(nd);
      for (auto& d : t->dims) d = Int();
      t->element.resize(1);
      return ok() && Signature(&t->element[0], depth + 1);
    }
    if (code == static_cast<std::uint32_t>(TypeCode::kStruct)) {
      t->code = TypeCode::kStruct;
      const std::uint32_t nf = Int();
      if (!ok()) return false;
      if (nf > lim_.max_fields) {
        Bad("struct with " + std::to_string(nf) + " fields exceeds the cap of " + std::to_string(lim_.max_fields));
        return false;
      }
      t->fields.resize(nf);
      for (Field& f : t->fields)
        if (!String(&f.name) || !Signature(&f.type, depth + 1)) return false;
      return true;
    }
    char buf[64];
    std::snprintf(buf, sizeof(buf), "unknown type code 0x%x in a signature", code);
    Bad(buf);
    return false;
  }

  bool Data(const Type& t, Value* v) {
    switch (t.code) {
      case TypeCode::kStruct:
        for (std::size_t i = 0; i < t.fields.size(); ++i)
          if (!Data(t.fields[i].type, &v->items[i])) return false;
        return true;
      case TypeCode::kArray: {
        std::uint64_t n = 1;
        for (std::size_t i = 0; i < t.dims.size(); ++i) {
          v->dims[i] = t.dims[i] != 0 ? t.dims[i] : Int();
          if (!ok()) return false;
          n *= v->dims[i];
          // every element takes at least one byte: more than a packet can hold is bad
          if (n > lim_.max_packet_bytes) {
            Bad("array of " + std::to_string(n) + "+ elements exceeds the packet cap");
            return false;
          }
        }
        if (v->items.size() != n) {
          const Value proto = MakeValue(t.element[0]);
          v->items.resize(n, proto);
        }
        for (Value& x : v->items)
          if (!Data(t.element[0], &x)) return false;
        return true;
      }
      case TypeCode::kString: return String(&v->text);
      case TypeCode::kBoolean: v->integer = Big(1) != 0; return ok();
      case TypeCode::kFloat: {
        const auto u = static_cast<std::uint32_t>(Big(4));
        float f;
        std::memcpy(&f, &u, 4);
        v->real = f;
        return ok();
      }
      case TypeCode::kDouble: {
        const std::uint64_t u = Big(8);
        std::memcpy(&v->real, &u, 8);
        return ok();
      }
      case TypeCode::kByte: v->integer = static_cast<std::int8_t>(Big(1)); return ok();
      case TypeCode::kShort: v->integer = static_cast<std::int16_t>(Big(2)); return ok();
      case TypeCode::kInt: v->integer = static_cast<std::int32_t>(Big(4)); return ok();
      case TypeCode::kLong: v->integer = static_cast<std::int64_t>(Big(8)); return ok();
    }
    Bad("bad type in declaration");
    return false;
  }

 private:
  const std::uint8_t* begin_;
  const std::uint8_t* p_;
  const std::uint8_t* end_;
  bool v2006_;
  const DecoderLimits& lim_;
  bool short_ = false;
  bool bad_ = false;
  std::string message_;
};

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
    Cursor c(p, p + n, Version::k2014, limits_);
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
  Cursor c(p, p + n, ver, limits_);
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
  Cursor b(p + head_len, v2014 ? p + head_len + len : p + n, ver, limits_);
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

  if (tag == kTagSampleDef) {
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
      return Fail(at, "declaration of '" + d.decl.name + "' has trailing or missing bytes");
    if (d.index < kFirstUserIndex) return Fail(at, "declaration under reserved index " + Hex(d.index));
    if (!ShapeOk(d.decl.type)) return Fail(at, "declaration of '" + d.decl.name + "' is malformed");
    if (ValueNodes(d.decl.type) > (1u << 20))
      return Fail(at, "sample '" + d.decl.name + "' declares more than 1048576 values");
    d.min_bytes = MinBytes(ver, d.decl.type);
    if (d.min_bytes > limits_.max_packet_bytes)
      return Fail(at, "sample '" + d.decl.name + "' would exceed the packet cap");
    const std::uint32_t index = d.index;
    if (const Declared* old = FindMutable(index)) {
      if (!(old->decl.name == d.decl.name && old->decl.type == d.decl.type))
        return Fail(at, "index " + Hex(index) + " redeclared as a different sample");
    } else {
      if (declared_.size() >= limits_.max_declarations)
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
