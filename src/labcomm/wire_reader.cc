#include "labcomm/wire_reader.h"

#include <cstdio>
#include <cstring>

namespace handjog::labcomm::internal {

bool WireReader::String(std::string* s) {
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

bool WireReader::Signature(Type* t, int depth) {
  if (depth > lim_.max_depth) {
    Bad("signature nested deeper than " + std::to_string(lim_.max_depth));
    return false;
  }
  if (++type_nodes_ > lim_.max_type_nodes) {
    Bad("signature of more than " + std::to_string(lim_.max_type_nodes) + " type nodes");
    return false;
  }
  const std::uint32_t code = Int();
  if (!ok()) return false;
  if (code >= kFirstUserIndex && typedefs_ != nullptr) {
    for (const TypeDefEntry& e : *typedefs_) {
      if (e.index != code) continue;
      if (depth + e.depth > lim_.max_depth) {
        Bad("signature nested deeper than " + std::to_string(lim_.max_depth) + " through typedef '" +
            e.decl.name + "'");
        return false;
      }
      type_nodes_ += e.nodes - 1;
      if (type_nodes_ > lim_.max_type_nodes) {
        Bad("signature of more than " + std::to_string(lim_.max_type_nodes) + " type nodes through typedef '" +
            e.decl.name + "'");
        return false;
      }
      *t = e.decl.type;
      return true;
    }
  }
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

bool WireReader::Data(const Type& t, Value* v) {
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
    // byte is unsigned on the wire, 0..255, as the reference implementation reads it
    case TypeCode::kByte: v->integer = static_cast<std::uint8_t>(Big(1)); return ok();
    case TypeCode::kShort: v->integer = static_cast<std::int16_t>(Big(2)); return ok();
    case TypeCode::kInt: v->integer = static_cast<std::int32_t>(Big(4)); return ok();
    case TypeCode::kLong: v->integer = static_cast<std::int64_t>(Big(8)); return ok();
  }
  Bad("bad type in declaration");
  return false;
}

}  // namespace handjog::labcomm::internal
