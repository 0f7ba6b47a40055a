// The encoder: the stream header, declarations and samples of one version.

#include <cstring>

#include "labcomm/codec.h"

namespace handjog::labcomm {
namespace {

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

}  // namespace handjog::labcomm
