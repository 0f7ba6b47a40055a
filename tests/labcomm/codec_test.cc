// Every vector of ../shared/facts/labcomm.md, byte for byte, both ways.

#include "labcomm/codec.h"

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "labcomm/samples.h"
#include "labcomm/types.h"

namespace handjog::labcomm {
namespace {

using Bytes = std::vector<std::uint8_t>;

// "11 02 'ab' 0000" -> bytes: hex pairs, 'quoted' ASCII, blanks ignored
Bytes B(const std::string& s) {
  Bytes out;
  for (std::size_t i = 0; i < s.size();) {
    if (s[i] == ' ') {
      ++i;
    } else if (s[i] == '\'') {
      const std::size_t j = s.find('\'', i + 1);
      for (std::size_t k = i + 1; k < j; ++k) out.push_back(static_cast<std::uint8_t>(s[k]));
      i = j + 1;
    } else {
      out.push_back(static_cast<std::uint8_t>(std::stoul(s.substr(i, 2), nullptr, 16)));
      i += 2;
    }
  }
  return out;
}

const std::string kSig = "11 02 04 'data' 10 01 07 26 0a 'jogbyjoint' 23";
const std::string kDbl =
    "3ff0000000000000 4000000000000000 4008000000000000 4010000000000000 "
    "4014000000000000 4018000000000000 401c000000000000";

SampleDecl Leap() { return ParseLc("sample struct { double data[7]; int jogbyjoint; } leap2extctrl;", "t")[0]; }

Value LeapValue() {
  LegacySample s;
  s.data = {1, 2, 3, 4, 5, 6, 7};
  s.jogbyjoint = 3;
  Value v = MakeValue(Leap().type);
  ToValue(s, &v);
  return v;
}

struct Stream {
  Bytes header, decl, data;
};

Stream Encode(Version v, bool bindings = false) {
  const Encoder e(v, bindings);
  Stream s;
  e.Header(&s.header);
  e.Declare(0x40, Leap(), &s.decl);
  EXPECT_TRUE(e.Sample(0x40, Leap().type, LeapValue(), &s.data));
  return s;
}

// decodes a whole stream fed `chunk` bytes at a time; returns the events
std::vector<DecodeEvent::Kind> DecodeAll(const Bytes& bytes, std::size_t chunk,
                                         StreamDecoder* d, LegacySample* last) {
  std::vector<DecodeEvent::Kind> kinds;
  for (std::size_t i = 0; i < bytes.size(); i += chunk) {
    const std::size_t n = std::min(chunk, bytes.size() - i);
    EXPECT_TRUE(d->Feed(bytes.data() + i, n));
    DecodeEvent ev;
    DecodeStatus st;
    while ((st = d->Next(&ev)) == DecodeStatus::kEvent) {
      kinds.push_back(ev.kind);
      if (ev.kind == DecodeEvent::Kind::kSample) FromValue(*ev.value, last);
    }
    EXPECT_EQ(st, DecodeStatus::kNeedMore) << d->error();
  }
  return kinds;
}

TEST(Signature, MatchesTheFactsFile) {
  Bytes sig;
  Encoder(Version::k2013).Signature(Leap().type, &sig);
  EXPECT_EQ(sig, B(kSig));
  EXPECT_EQ(sig.size(), 23u);
  Bytes sig14;
  Encoder(Version::k2014).Signature(Leap().type, &sig14);
  EXPECT_EQ(sig14, B(kSig));
}

TEST(Varint, PackedMostSignificantGroupFirst) {
  const std::pair<std::uint32_t, std::string> cases[] = {
      {0, "00"}, {0x7f, "7f"}, {0x80, "81 00"}, {0x3fff, "ff 7f"},
      {0x4000, "81 80 00"}, {0xffffffffu, "8f ff ff ff 7f"}};
  for (const auto& [v, hex] : cases) {
    Bytes out;
    AppendVarint(v, &out);
    EXPECT_EQ(out, B(hex)) << v;
    EXPECT_EQ(VarintSize(v), out.size());
  }
}

TEST(Version2006, DeclarationAndData) {
  const Stream s = Encode(Version::k2006);
  EXPECT_TRUE(s.header.empty());
  EXPECT_EQ(s.decl, B("00000002 00000040 0000000c 'leap2extctrl' 00000011 00000002 00000004 'data' "
                      "00000010 00000001 00000007 00000026 0000000a 'jogbyjoint' 00000023"));
  EXPECT_EQ(s.decl.size(), 74u);
  EXPECT_EQ(s.data, B("00000040 " + kDbl + " 00000003"));
  EXPECT_EQ(s.data.size(), 64u);
}

TEST(Version2013, HeaderDeclarationAndData) {
  const Stream s = Encode(Version::k2013);
  EXPECT_EQ(s.header, B("0b 'LabComm2013'"));
  EXPECT_EQ(s.decl, B("02 40 0c 'leap2extctrl' " + kSig));
  EXPECT_EQ(s.decl.size(), 38u);
  EXPECT_EQ(s.data, B("40 " + kDbl + " 00000003"));
  EXPECT_EQ(s.data.size(), 61u);
}

TEST(Version2014, V1HeaderDeclarationAndData) {
  const Stream s = Encode(Version::k2014);
  EXPECT_EQ(s.header, B("01 0f 0e 'LabComm2014.v1'"));
  EXPECT_EQ(s.decl, B("02 26 40 0c 'leap2extctrl' 17 " + kSig));
  EXPECT_EQ(s.decl.size(), 40u);
  EXPECT_EQ(s.data, B("40 3c " + kDbl + " 00000003"));
  EXPECT_EQ(s.data.size(), 62u);
}

TEST(Version2014, PreV1SameDeclarationAndData) {
  const Stream s = Encode(Version::k2014Pre);
  EXPECT_EQ(s.header, B("01 0c 0b 'LabComm2014'"));
  EXPECT_EQ(s.decl, B("02 26 40 0c 'leap2extctrl' 17 " + kSig));
  EXPECT_EQ(s.data, B("40 3c " + kDbl + " 00000003"));
  const Stream bound = Encode(Version::k2014Pre, true);
  EXPECT_EQ(bound.decl, B("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 05 02 40 00"));
}

TEST(Version2014, MoreVectors) {
  const auto decls = ParseLc("sample int v[_]; sample string s; sample boolean b;", "t");
  const Encoder e(Version::k2014);
  Value v = MakeValue(decls[0].type);
  v.dims = {2};
  v.items.assign(2, Value{});
  v.items[0].integer = 1;
  v.items[1].integer = 2;
  Value s = MakeValue(decls[1].type);
  s.text = "hi";
  Value b = MakeValue(decls[2].type);
  b.integer = 1;
  Bytes out;
  ASSERT_TRUE(e.Sample(0x40, decls[0].type, v, &out));
  EXPECT_EQ(out, B("40 09 02 00000001 00000002"));
  out.clear();
  ASSERT_TRUE(e.Sample(0x41, decls[1].type, s, &out));
  EXPECT_EQ(out, B("41 03 02 68 69"));
  out.clear();
  ASSERT_TRUE(e.Sample(0x42, decls[2].type, b, &out));
  EXPECT_EQ(out, B("42 01 01"));

  // and they decode back, declared in that order
  StreamDecoder d;
  Bytes stream;
  e.Header(&stream);
  for (std::uint32_t i = 0; i < 3; ++i) e.Declare(0x40 + i, decls[i], &stream);
  for (const char* hex : {"40 09 02 00000001 00000002", "41 03 02 68 69", "42 01 05"}) {
    const Bytes x = B(hex);
    stream.insert(stream.end(), x.begin(), x.end());
  }
  ASSERT_TRUE(d.Feed(stream.data(), stream.size()));
  DecodeEvent ev;
  std::vector<std::string> lines;
  while (d.Next(&ev) == DecodeStatus::kEvent)
    if (ev.kind == DecodeEvent::Kind::kSample) lines.push_back(FormatValue(ev.decl->type, *ev.value));
  ASSERT_FALSE(d.failed()) << d.error();
  // any non-zero boolean reads true
  EXPECT_EQ(lines, (std::vector<std::string>{"[1, 2]", "\"hi\"", "true"}));
}

TEST(Decoder, EveryVersionRoundTripsInAnyChunking) {
  for (Version v : {Version::k2006, Version::k2013, Version::k2014Pre, Version::k2014}) {
    const Stream s = Encode(v, v == Version::k2014Pre);
    Bytes all = s.header;
    all.insert(all.end(), s.decl.begin(), s.decl.end());
    for (int k = 0; k < 3; ++k) all.insert(all.end(), s.data.begin(), s.data.end());
    for (std::size_t chunk : {std::size_t{1}, std::size_t{3}, std::size_t{7}, all.size()}) {
      StreamDecoder d;
      LegacySample got;
      const auto kinds = DecodeAll(all, chunk, &d, &got);
      ASSERT_FALSE(d.failed()) << VersionName(v) << ": " << d.error();
      ASSERT_TRUE(d.version().has_value());
      EXPECT_EQ(*d.version(), v);
      std::size_t samples = 0;
      for (auto k : kinds) samples += k == DecodeEvent::Kind::kSample;
      EXPECT_EQ(samples, 3u) << VersionName(v) << " chunk " << chunk;
      EXPECT_EQ(got.data, (std::array<double, 7>{1, 2, 3, 4, 5, 6, 7}));
      EXPECT_EQ(got.jogbyjoint, 3);
      EXPECT_EQ(d.IndexOf(Leap()).value_or(0), 0x40u);
      EXPECT_EQ(d.bytes_consumed(), all.size());
    }
  }
}

TEST(Decoder, LearnsTheIndexFromTheDeclaration) {
  // a 2006 Java peer used 0x80
  const Encoder e(Version::k2006);
  Bytes all;
  e.Declare(0x80, Leap(), &all);
  e.Sample(0x80, Leap().type, LeapValue(), &all);
  StreamDecoder d;
  LegacySample got;
  DecodeAll(all, 5, &d, &got);
  ASSERT_FALSE(d.failed()) << d.error();
  EXPECT_EQ(d.IndexOf(Leap()).value_or(0), 0x80u);
  EXPECT_EQ(got.jogbyjoint, 3);
}

// feeds bytes all at once, expects an error containing `what`
void ExpectError(const Bytes& bytes, const std::string& what,
                 std::optional<Version> expect = std::nullopt) {
  StreamDecoder d(expect);
  d.Feed(bytes.data(), bytes.size());
  DecodeEvent ev;
  DecodeStatus st;
  while ((st = d.Next(&ev)) == DecodeStatus::kEvent) {
  }
  ASSERT_EQ(st, DecodeStatus::kError) << "no error for: " << what;
  EXPECT_NE(d.error().find(what), std::string::npos) << d.error();
  EXPECT_EQ(d.Next(&ev), DecodeStatus::kError) << "an error must stick";
}

Bytes V1(const std::string& rest) { return B("01 0f 0e 'LabComm2014.v1' " + rest); }

TEST(Decoder, ClearErrors) {
  ExpectError(B("47 45 54 20 2f"), "not a LabComm stream (first byte 0x47)");
  ExpectError(B("0b 'LabComm2012'"), "bad LabComm2013 header");
  ExpectError(B("01 0f 0e 'LabComm2014.v9'"), "unknown LabComm version \"LabComm2014.v9\"");
  ExpectError(B("0b 'LabComm2013'"), "wrong LabComm version: the peer speaks 2013, expected 2014",
              Version::k2014);
  ExpectError(B("01 0c 0b 'LabComm2014'"), "the peer speaks 2014-pre, expected 2014", Version::k2014);
  ExpectError(V1("40 3c " + kDbl + " 00000003"), "byte 17: sample with unknown index 0x40");
  ExpectError(V1("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 40 3d " + kDbl + " 00000003 00"),
              "1 trailing bytes");
  ExpectError(V1("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 40 3b " + kDbl + " 000000"),
              "too short");
  ExpectError(V1("45 8f ff ff ff 7f"), "exceeds the cap");
  ExpectError(V1("45 ff ff ff ff ff 7f"), "varint");
  ExpectError(V1("02 05 40 01 'x' 01 7e"), "unknown type code 0x7e");
  ExpectError(V1("01 02 01 'x'"), "VERSION packet after the start");
  ExpectError(B("0b 'LabComm2013' 07 40"), "unknown tag 0x07");
  ExpectError(B("0b 'LabComm2013' 02 40 01 'x' 27 40 8f ff ff ff 7f"), "string of");
  ExpectError(B("0b 'LabComm2013' 02 40 01 'x' 10 01 00 23 40 8f ff ff ff 7f"), "array of");
  ExpectError(V1("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 02 05 40 01 'y' 01 23"),
              "redeclared as a different sample");
  ExpectError(V1("02 05 10 01 'x' 01 23"), "reserved index 0x10");
}

TEST(Decoder, TruncatedIsNotAnErrorUntilTheStreamSaysSo) {
  // a 2014 packet cut short is simply waited for...
  const Bytes full = V1("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 40 3c " + kDbl + " 00000003");
  StreamDecoder d;
  d.Feed(full.data(), full.size() - 1);
  DecodeEvent ev;
  while (d.Next(&ev) == DecodeStatus::kEvent) {
  }
  EXPECT_FALSE(d.failed());
  // ...but a body that ends before its declared contents is an error
  ExpectError(V1("02 10 40 0c 'leap2extctrl' 17 " + kSig), "signature length runs past the packet");
}

TEST(Decoder, SkipsOptionalPacketsOf2014) {
  const Bytes s = V1("3f 02 01 'p' 04 02 41 23 07 01 00 05 02 40 00");
  StreamDecoder d;
  d.Feed(s.data(), s.size());
  DecodeEvent ev;
  int skipped = 0;
  while (d.Next(&ev) == DecodeStatus::kEvent) skipped += ev.kind == DecodeEvent::Kind::kSkipped;
  EXPECT_FALSE(d.failed()) << d.error();
  EXPECT_EQ(skipped, 4);
}

TEST(Decoder, BufferCapIsAnError) {
  DecoderLimits lim;
  lim.max_buffered_bytes = 16;
  StreamDecoder d(std::nullopt, lim);
  const Bytes b(17, 0);
  EXPECT_FALSE(d.Feed(b.data(), b.size()));
  EXPECT_NE(d.error().find("pending without a complete packet"), std::string::npos);
}

// LabComm 2013's TYPEDEF (tag 0x01, as the reference Python encoder emits for an
// explicit `typedef`): declared like a sample, named by its index in later signatures
const std::string k2013 = "0b 'LabComm2013' ";
const std::string kTypedefPose = "01 40 04 'pose' 10 01 03 26 ";
const std::string kSampleOfPose = "02 41 05 'state' 11 02 01 'p' 40 01 'n' 21 ";
const std::string kPoseData =
    "41 3ff0000000000000 4000000000000000 4008000000000000 ff";

TEST(Version2013, TypedefIsDeclaredAndASampleDecodesThroughIt) {
  const Bytes s = B(k2013 + kTypedefPose + kSampleOfPose + kPoseData);
  StreamDecoder d;
  d.Feed(s.data(), s.size());
  DecodeEvent ev;
  std::vector<DecodeEvent::Kind> kinds;
  std::string typedef_lc, sample_lc, value;
  while (d.Next(&ev) == DecodeStatus::kEvent) {
    kinds.push_back(ev.kind);
    if (ev.kind == DecodeEvent::Kind::kTypeDef) typedef_lc = DeclToLc(*ev.decl);
    if (ev.kind == DecodeEvent::Kind::kDeclaration) sample_lc = DeclToLc(*ev.decl);
    if (ev.kind == DecodeEvent::Kind::kSample) value = FormatValue(ev.decl->type, *ev.value);
  }
  ASSERT_FALSE(d.failed()) << d.error();
  EXPECT_EQ(kinds, (std::vector<DecodeEvent::Kind>{DecodeEvent::Kind::kVersion, DecodeEvent::Kind::kTypeDef,
                                                    DecodeEvent::Kind::kDeclaration, DecodeEvent::Kind::kSample}));
  EXPECT_EQ(typedef_lc, "sample double pose[3];");
  EXPECT_EQ(sample_lc, "sample struct { double p[3]; byte n; } state;");
  // the byte is unsigned, 0..255, as the reference reads it
  EXPECT_EQ(value, "{p: [1, 2, 3], n: 255}");
  EXPECT_TRUE(d.Finish());
}

TEST(Version2013, TypedefErrorsAreClear) {
  // a type that refers to itself: its index is not a type until it is declared
  ExpectError(B(k2013 + "01 40 01 't' 11 01 01 'a' 40"), "byte 12: unknown type code 0x40");
  // data under a typedef's index
  ExpectError(B(k2013 + kTypedefPose + "40 00"), "which is a typedef, not a sample");
  // a typedef and a sample under one index
  ExpectError(B(k2013 + kTypedefPose + "02 40 01 'x' 23"), "index 0x40 is already a typedef");
  // each typedef twice the one before: the expansion is capped, not allocated
  std::string chain = k2013 + "01 40 01 't' 23 ";
  for (int i = 1; i < 20; ++i) {
    char idx[4];
    std::snprintf(idx, sizeof(idx), "%02x", 0x40 + i - 1);
    char me[4];
    std::snprintf(me, sizeof(me), "%02x", 0x40 + i);
    chain += std::string("01 ") + me + " 01 't' 11 02 01 'a' " + idx + " 01 'b' " + idx + " ";
  }
  ExpectError(B(chain), "type nodes");
  // typedefs nested through each other count toward the depth cap
  std::string deep = k2013 + "01 40 01 't' 23 ";
  for (int i = 1; i < 20; ++i) {
    char idx[4], me[4];
    std::snprintf(idx, sizeof(idx), "%02x", 0x40 + i - 1);
    std::snprintf(me, sizeof(me), "%02x", 0x40 + i);
    deep += std::string("01 ") + me + " 01 't' 11 01 01 'a' " + idx + " ";
  }
  ExpectError(B(deep), "nested deeper than 16 through typedef");
}

TEST(Decoder, ByteIsShownUnsigned) {
  const Bytes s = V1("02 05 40 01 'b' 01 21 40 01 ff 40 01 7f 40 01 80");
  StreamDecoder d;
  d.Feed(s.data(), s.size());
  DecodeEvent ev;
  std::vector<std::string> shown;
  while (d.Next(&ev) == DecodeStatus::kEvent)
    if (ev.kind == DecodeEvent::Kind::kSample) shown.push_back(FormatValue(ev.decl->type, *ev.value));
  EXPECT_EQ(shown, (std::vector<std::string>{"255", "127", "128"}));
  // and it encodes back to the same byte
  Bytes out;
  Value v;
  v.integer = 255;
  Type byte;
  byte.code = TypeCode::kByte;
  ASSERT_TRUE(Encoder(Version::k2014).Sample(0x40, byte, v, &out));
  EXPECT_EQ(out, B("40 01 ff"));
}

TEST(Decoder, FinishNamesWhatTheEndOfTheStreamCut) {
  const Bytes full = V1("02 26 40 0c 'leap2extctrl' 17 " + kSig + " 40 3c " + kDbl + " 00000003");
  {
    StreamDecoder d;
    d.Feed(full.data(), full.size());
    DecodeEvent ev;
    while (d.Next(&ev) == DecodeStatus::kEvent) {
    }
    EXPECT_TRUE(d.Finish()) << d.error();
  }
  {
    // the last 20 bytes of the sample never came
    StreamDecoder d;
    d.Feed(full.data(), full.size() - 20);
    DecodeEvent ev;
    while (d.Next(&ev) == DecodeStatus::kEvent) {
    }
    EXPECT_FALSE(d.Finish());
    EXPECT_EQ(d.error(), "byte 57: the stream ends inside sample 0x40 'leap2extctrl' (42 bytes of it)");
  }
  {
    // 2013 has no lengths: a cut declaration is only known at the end
    const Bytes s13 = B(k2013 + "02 40 0c 'leap2extctrl' 11 02 04 'da'");
    StreamDecoder d;
    d.Feed(s13.data(), s13.size());
    DecodeEvent ev;
    while (d.Next(&ev) == DecodeStatus::kEvent) {
    }
    EXPECT_FALSE(d.Finish());
    EXPECT_EQ(d.error(), "byte 12: the stream ends inside a declaration (20 bytes of it)");
  }
  {
    StreamDecoder d;
    EXPECT_FALSE(d.Finish());
    EXPECT_EQ(d.error(), "byte 0: no bytes (an empty stream is not a LabComm stream)");
  }
  {
    const Bytes cut = B("0b 'LabCo'");
    StreamDecoder d;
    d.Feed(cut.data(), cut.size());
    DecodeEvent ev;
    EXPECT_EQ(d.Next(&ev), DecodeStatus::kNeedMore);
    EXPECT_FALSE(d.Finish());
    EXPECT_EQ(d.error(), "byte 0: the stream ends inside the version header (6 bytes of it)");
  }
}

TEST(Lc, ParsesAndPrintsTheProjectSamples) {
  const ProjectSamples& s = Samples();
  EXPECT_EQ(DeclToLc(s.leap2extctrl), "sample struct { double data[7]; int jogbyjoint; } leap2extctrl;");
  EXPECT_EQ(s.leap2extctrl.type, s.extctrl2leap.type);
  EXPECT_EQ(DeclToLc(s.joint_reference),
            "sample struct { double position[6]; double velocity[6]; double gripper; long sequence; "
            "long stamp_ns; } joint_reference;");
  EXPECT_EQ(DeclToLc(ParseLc("sample int m[2, _][3];", "t")[0]), "sample int m[2, _][3];");
}

TEST(Lc, ErrorsNameTheLine) {
  try {
    ParseLc("sample struct {\n double x;\n flaot y; } s;", "my.lc");
    FAIL();
  } catch (const std::exception& e) {
    EXPECT_STREQ(e.what(), "my.lc:3: expected a type, found 'flaot'");
  }
}

TEST(Encoder, RejectsAValueOfTheWrongShape) {
  Value v = LeapValue();
  v.items[0].items.pop_back();
  Bytes out;
  EXPECT_FALSE(Encoder(Version::k2014).Sample(0x40, Leap().type, v, &out));
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace handjog::labcomm
