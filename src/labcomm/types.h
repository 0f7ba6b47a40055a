#pragma once
// LabComm's type system: signatures as a small tree, sample declarations, and a
// generic value that any declared sample decodes into. Configure-time types: they
// allocate when built, but decoding into an existing Value of the same shape reuses
// its storage (no allocation in steady state).

#include <cstdint>
#include <string>
#include <vector>

namespace handjog::labcomm {

// Type codes shared by every LabComm version (facts: labcomm.md).
enum class TypeCode : std::uint8_t {
  kArray = 0x10,
  kStruct = 0x11,
  kBoolean = 0x20,
  kByte = 0x21,
  kShort = 0x22,
  kInt = 0x23,
  kLong = 0x24,
  kFloat = 0x25,
  kDouble = 0x26,
  kString = 0x27,
};

// True for the codes 0x20..0x27.
bool IsPrimitive(std::uint32_t code);
// Fixed wire width in bytes of a primitive (0 for string, array, struct).
int PrimitiveSize(TypeCode code);
// The .lc keyword of a primitive ("double"), or "?".
const char* PrimitiveName(TypeCode code);

struct Field;

// One node of a signature: a primitive, an array (dims, 0 = variable, then one
// element type) or a struct (fields in order).
struct Type {
  TypeCode code = TypeCode::kInt;
  std::vector<std::uint32_t> dims;   // arrays only
  std::vector<Type> element;         // arrays only: exactly one
  std::vector<Field> fields;         // structs only
};

struct Field {
  std::string name;
  Type type;
};

bool operator==(const Type& a, const Type& b);
bool operator==(const Field& a, const Field& b);

// A declared sample: what SAMPLE_DEF carries.
struct SampleDecl {
  std::string name;
  Type type;
};

// A decoded (or to-be-encoded) value of some Type. Scalars use `integer`
// (boolean, byte, short, int, long) or `real` (float, double); strings use `text`;
// arrays keep their actual dims and elements row-major in `items`; structs keep one
// item per field.
struct Value {
  std::int64_t integer = 0;
  double real = 0.0;
  std::string text;
  std::vector<std::uint32_t> dims;
  std::vector<Value> items;
};

// A zero value of `type` (variable array dimensions 0). Allocates.
Value MakeValue(const Type& type);

// The type as .lc source: `struct { double data[7]; int jogbyjoint; }`.
std::string TypeToLc(const Type& type);
// A declaration as .lc source: `sample struct { ... } leap2extctrl;`.
std::string DeclToLc(const SampleDecl& decl);
// A value as one readable line: `{data: [1, 2, 3], jogbyjoint: 3}`.
std::string FormatValue(const Type& type, const Value& value);

// Parses .lc source: a sequence of `sample TYPE NAME[dims];` declarations with
// primitives, `struct { TYPE NAME[dims]; ... }` and dimensions `[7]`, `[_]`,
// `[2, _]`. Throws InputError("what: line N: ...") naming `what`.
std::vector<SampleDecl> ParseLc(const std::string& source, const std::string& what);

}  // namespace handjog::labcomm
