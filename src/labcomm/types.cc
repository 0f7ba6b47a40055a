#include "labcomm/types.h"

#include <cctype>
#include <cstdio>

#include "core/errors.h"

namespace handjog::labcomm {

bool IsPrimitive(std::uint32_t code) { return code >= 0x20 && code <= 0x27; }

int PrimitiveSize(TypeCode code) {
  switch (code) {
    case TypeCode::kBoolean:
    case TypeCode::kByte: return 1;
    case TypeCode::kShort: return 2;
    case TypeCode::kInt:
    case TypeCode::kFloat: return 4;
    case TypeCode::kLong:
    case TypeCode::kDouble: return 8;
    default: return 0;
  }
}

const char* PrimitiveName(TypeCode code) {
  switch (code) {
    case TypeCode::kBoolean: return "boolean";
    case TypeCode::kByte: return "byte";
    case TypeCode::kShort: return "short";
    case TypeCode::kInt: return "int";
    case TypeCode::kLong: return "long";
    case TypeCode::kFloat: return "float";
    case TypeCode::kDouble: return "double";
    case TypeCode::kString: return "string";
    default: return "?";
  }
}

bool operator==(const Type& a, const Type& b) {
  return a.code == b.code && a.dims == b.dims && a.element == b.element && a.fields == b.fields;
}

bool operator==(const Field& a, const Field& b) { return a.name == b.name && a.type == b.type; }

Value MakeValue(const Type& type) {
  Value v;
  if (type.code == TypeCode::kStruct) {
    for (const Field& f : type.fields) v.items.push_back(MakeValue(f.type));
  } else if (type.code == TypeCode::kArray) {
    std::size_t n = 1;
    for (std::uint32_t d : type.dims) {
      v.dims.push_back(d);
      n *= d;
    }
    v.items.assign(n, MakeValue(type.element[0]));
  }
  return v;
}

namespace {

// `TYPE` and the array suffix `[dims]` that .lc writes after the field name
void SplitLc(const Type& t, std::string* head, std::string* suffix) {
  if (t.code == TypeCode::kArray) {
    std::string inner_suffix;
    SplitLc(t.element[0], head, &inner_suffix);
    std::string s = "[";
    for (std::size_t i = 0; i < t.dims.size(); ++i) {
      if (i) s += ", ";
      s += t.dims[i] == 0 ? std::string("_") : std::to_string(t.dims[i]);
    }
    *suffix = s + "]" + inner_suffix;
    return;
  }
  suffix->clear();
  if (t.code == TypeCode::kStruct) {
    std::string s = "struct {";
    for (const Field& f : t.fields) {
      std::string h, x;
      SplitLc(f.type, &h, &x);
      s += " " + h + " " + f.name + x + ";";
    }
    *head = s + " }";
    return;
  }
  *head = PrimitiveName(t.code);
}

void FormatInto(const Type& t, const Value& v, std::string* out) {
  char buf[64];
  switch (t.code) {
    case TypeCode::kStruct:
      *out += "{";
      for (std::size_t i = 0; i < t.fields.size() && i < v.items.size(); ++i) {
        if (i) *out += ", ";
        *out += t.fields[i].name + ": ";
        FormatInto(t.fields[i].type, v.items[i], out);
      }
      *out += "}";
      return;
    case TypeCode::kArray:
      *out += "[";
      for (std::size_t i = 0; i < v.items.size(); ++i) {
        if (i) *out += ", ";
        FormatInto(t.element[0], v.items[i], out);
      }
      *out += "]";
      return;
    case TypeCode::kString: {
      *out += "\"";
      for (char c : v.text) {
        if (c == '"' || c == '\\') {
          *out += '\\';
          *out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
          std::snprintf(buf, sizeof(buf), "\\x%02x", static_cast<unsigned char>(c));
          *out += buf;
        } else {
          *out += c;
        }
      }
      *out += "\"";
      return;
    }
    case TypeCode::kBoolean: *out += v.integer ? "true" : "false"; return;
    case TypeCode::kFloat:
    case TypeCode::kDouble:
      std::snprintf(buf, sizeof(buf), "%.17g", v.real);
      *out += buf;
      return;
    default:
      *out += std::to_string(v.integer);
      return;
  }
}

// a tiny tokenizer + recursive descent parser for the .lc subset we need
class LcParser {
 public:
  LcParser(const std::string& src, const std::string& what) : src_(src), what_(what) { Advance(); }

  std::vector<SampleDecl> Parse() {
    std::vector<SampleDecl> out;
    while (!tok_.empty()) {
      Expect("sample");
      SampleDecl d;
      Type head = ParseType();
      d.name = Identifier("a sample name");
      d.type = ParseDims(std::move(head));
      Expect(";");
      for (const SampleDecl& o : out)
        if (o.name == d.name) Fail("sample '" + d.name + "' declared twice");
      out.push_back(std::move(d));
    }
    if (out.empty()) Fail("no sample declared");
    return out;
  }

 private:
  [[noreturn]] void Fail(const std::string& msg) const {
    throw InputError(what_, tok_line_, msg);
  }

  void Advance() {
    // skip blanks and // comments
    while (pos_ < src_.size()) {
      if (src_[pos_] == '\n') {
        ++line_;
        ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(src_[pos_]))) {
        ++pos_;
      } else if (src_.compare(pos_, 2, "//") == 0) {
        while (pos_ < src_.size() && src_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
    tok_line_ = line_;
    tok_.clear();
    if (pos_ >= src_.size()) return;
    const char c = src_[pos_];
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      while (pos_ < src_.size() &&
             (std::isalnum(static_cast<unsigned char>(src_[pos_])) || src_[pos_] == '_'))
        tok_ += src_[pos_++];
    } else {
      tok_ = std::string(1, c);
      ++pos_;
    }
  }

  void Expect(const char* t) {
    if (tok_ != t) Fail(std::string("expected '") + t + "', found '" + (tok_.empty() ? "end of text" : tok_) + "'");
    Advance();
  }

  std::string Identifier(const char* what) {
    if (tok_.empty() || !(std::isalpha(static_cast<unsigned char>(tok_[0])) || tok_[0] == '_') ||
        tok_ == "_")
      Fail(std::string("expected ") + what + ", found '" + (tok_.empty() ? "end of text" : tok_) + "'");
    std::string s = tok_;
    Advance();
    return s;
  }

  Type ParseType() {
    static const struct { const char* name; TypeCode code; } kPrims[] = {
        {"boolean", TypeCode::kBoolean}, {"byte", TypeCode::kByte},     {"short", TypeCode::kShort},
        {"int", TypeCode::kInt},         {"long", TypeCode::kLong},     {"float", TypeCode::kFloat},
        {"double", TypeCode::kDouble},   {"string", TypeCode::kString}};
    for (const auto& p : kPrims)
      if (tok_ == p.name) {
        Advance();
        Type t;
        t.code = p.code;
        return t;
      }
    if (tok_ != "struct") Fail("expected a type, found '" + (tok_.empty() ? std::string("end of text") : tok_) + "'");
    Advance();
    Expect("{");
    Type t;
    t.code = TypeCode::kStruct;
    while (tok_ != "}") {
      if (tok_.empty()) Fail("unterminated struct");
      Field f;
      Type head = ParseType();
      f.name = Identifier("a field name");
      f.type = ParseDims(std::move(head));
      Expect(";");
      for (const Field& o : t.fields)
        if (o.name == f.name) Fail("field '" + f.name + "' declared twice");
      t.fields.push_back(std::move(f));
    }
    Advance();
    return t;
  }

  // `[a, b][c]` after a name: the first bracket is the outermost array
  Type ParseDims(Type element) {
    std::vector<std::vector<std::uint32_t>> groups;
    while (tok_ == "[") {
      Advance();
      std::vector<std::uint32_t> dims;
      for (;;) {
        if (tok_ == "_") {
          dims.push_back(0);
        } else if (!tok_.empty() && std::isdigit(static_cast<unsigned char>(tok_[0]))) {
          for (char c : tok_)
            if (!std::isdigit(static_cast<unsigned char>(c))) Fail("bad dimension '" + tok_ + "'");
          if (tok_.size() > 9) Fail("dimension '" + tok_ + "' is too large");
          const unsigned long v = std::stoul(tok_);
          if (v == 0) Fail("a fixed dimension must be positive (use _ for variable)");
          dims.push_back(static_cast<std::uint32_t>(v));
        } else {
          Fail("expected a dimension, found '" + (tok_.empty() ? std::string("end of text") : tok_) + "'");
        }
        Advance();
        if (tok_ == ",") {
          Advance();
          continue;
        }
        Expect("]");
        break;
      }
      groups.push_back(std::move(dims));
    }
    Type t = std::move(element);
    for (auto it = groups.rbegin(); it != groups.rend(); ++it) {
      Type a;
      a.code = TypeCode::kArray;
      a.dims = *it;
      a.element.push_back(std::move(t));
      t = std::move(a);
    }
    return t;
  }

  const std::string& src_;
  const std::string& what_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int tok_line_ = 1;
  std::string tok_;
};

}  // namespace

std::string TypeToLc(const Type& type) {
  std::string head, suffix;
  SplitLc(type, &head, &suffix);
  return suffix.empty() ? head : head + " _" + suffix;
}

std::string DeclToLc(const SampleDecl& decl) {
  std::string head, suffix;
  SplitLc(decl.type, &head, &suffix);
  return "sample " + head + " " + decl.name + suffix + ";";
}

std::string FormatValue(const Type& type, const Value& value) {
  std::string s;
  FormatInto(type, value, &s);
  return s;
}

std::vector<SampleDecl> ParseLc(const std::string& source, const std::string& what) {
  return LcParser(source, what).Parse();
}

}  // namespace handjog::labcomm
