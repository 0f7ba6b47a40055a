#pragma once
// LabComm wire codec, bytes in / bytes out (no sockets): an Encoder for the
// stream header, declarations and samples of one version (codec_encoder.cc), and a
// StreamDecoder that takes bytes in arbitrary chunks (as TCP delivers them), detects
// the version from the first bytes, learns declarations and decodes samples
// (stream_decoder.cc, reading with wire_reader.h). Facts: labcomm.md.
//
// Real-time use: Encoder::Sample appends into a vector whose capacity the caller
// reserved (no allocation); StreamDecoder::Feed/Next decode a sample into a Value
// kept per declaration, so once every sample has been seen once, decoding allocates
// nothing. Declarations allocate (they happen once per connection).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "labcomm/types.h"

namespace handjog::labcomm {

// The wire generations. k2014 sends "LabComm2014.v1"; k2014Pre sends "LabComm2014"
// (late 2014 / early 2015 releases); 2013 and 2006 as in the facts file.
enum class Version : std::uint8_t { k2006, k2013, k2014Pre, k2014 };

// True for the 2014 generations, whose packets carry their length.
constexpr bool Is2014(Version v) { return v == Version::k2014 || v == Version::k2014Pre; }

// "2006", "2013", "2014-pre", "2014": the names the command line and scenarios use.
const char* VersionName(Version v);
// Inverse of VersionName; nullopt for anything else.
std::optional<Version> ParseVersionName(const std::string& name);
// The version string on the wire ("LabComm2014.v1"); "" for 2006 (no header).
const char* VersionString(Version v);

inline constexpr std::uint32_t kFirstUserIndex = 0x40;

// Tags of LabComm 2013/2014 (2006 uses 0x02 for declarations too).
enum Tag : std::uint32_t {
  kTagVersion = 0x01,
  kTagSampleDef = 0x02,
  kTagSampleRef = 0x03,
  kTagTypeDef = 0x04,
  kTagTypeBinding = 0x05,
  kTagPragma = 0x3f,
};
// LabComm 2013's TYPEDEF (the reference encoders emit it for an explicit `typedef`):
// `01 index name signature`, like a sample declaration; later signatures name the
// type by its index.
inline constexpr std::uint32_t kTag2013TypeDef = 0x01;

class Encoder {
 public:
  // type_bindings: after each declaration send TYPE_BINDING `05 02 <idx> 00` as
  // some 2014 C/Java builds did (2014 versions only).
  explicit Encoder(Version version, bool type_bindings = false)
      : version_(version), type_bindings_(type_bindings) {}

  Version version() const { return version_; }
  // Appends the stream header: nothing (2006), the string (2013), VERSION (2014).
  void Header(std::vector<std::uint8_t>* out) const;
  // Appends a declaration of `decl` under `index` (>= 0x40).
  void Declare(std::uint32_t index, const SampleDecl& decl, std::vector<std::uint8_t>* out) const;
  // Appends one sample. False (nothing appended) if `value` does not have the
  // shape of `type`. Real-time safe when out's capacity suffices.
  bool Sample(std::uint32_t index, const Type& type, const Value& value,
              std::vector<std::uint8_t>* out) const noexcept;

  // Appends a protocol integer (varint, or int32 for 2006) / a string.
  void Int(std::uint32_t v, std::vector<std::uint8_t>* out) const noexcept;
  void String(const std::string& s, std::vector<std::uint8_t>* out) const noexcept;
  // Appends the signature of `type` in this version's encoding.
  void Signature(const Type& type, std::vector<std::uint8_t>* out) const;

 private:
  Version version_;
  bool type_bindings_;
};

// The packed32 varint of 2013/2014: 7-bit groups, most significant first.
void AppendVarint(std::uint32_t v, std::vector<std::uint8_t>* out) noexcept;
std::size_t VarintSize(std::uint32_t v) noexcept;

// Caps that turn hostile or broken input into an error instead of memory use.
struct DecoderLimits {
  std::size_t max_packet_bytes = 64 * 1024;   // one packet (2014 length, or 2013/2006 parse)
  std::size_t max_buffered_bytes = 256 * 1024;  // unconsumed input kept between Feeds
  std::uint32_t max_string_bytes = 4096;
  std::uint32_t max_fields = 256;
  std::uint32_t max_dims = 8;
  int max_depth = 16;
  std::size_t max_declarations = 256;      // samples and typedefs together
  std::size_t max_type_nodes = 16384;      // one signature, typedef references expanded
};

struct DecodeEvent {
  enum class Kind : std::uint8_t {
    kVersion,      // the version header was read (version() is set)
    kDeclaration,  // a sample was declared (index, decl)
    kSample,       // a sample arrived (index, decl, value)
    kSkipped,      // a packet the decoder accepts and ignores (tag: its tag)
    kTypeDef,      // a 2013 TYPEDEF was declared (index, decl: its name and type)
  };
  Kind kind = Kind::kVersion;
  std::uint32_t index = 0;
  std::uint32_t tag = 0;
  const SampleDecl* decl = nullptr;
  const Value* value = nullptr;   // valid until the next Next()/Feed()/Reset()
  std::size_t offset = 0;         // stream offset of the packet's first byte
  std::size_t size = 0;           // packet size in bytes
};

namespace internal {
// A LabComm 2013 TYPEDEF the stream declared: signatures refer to it by its index
// (a type code >= 0x40) and decode through its type. `nodes` and `depth` are those
// of `decl.type` (a primitive: 1 and 0), kept to cap what a reference expands to.
struct TypeDefEntry {
  std::uint32_t index = 0;
  SampleDecl decl;
  std::size_t nodes = 1;
  int depth = 0;
};
}  // namespace internal

enum class DecodeStatus : std::uint8_t { kEvent, kNeedMore, kError };

class StreamDecoder {
 public:
  // expect: the version the peer must speak (an error otherwise); nullopt detects
  // it from the first bytes.
  explicit StreamDecoder(std::optional<Version> expect = std::nullopt,
                         const DecoderLimits& limits = {});

  // Forgets everything (new connection). Not real-time (may free declarations).
  void Reset();
  // Appends received bytes. False (and error()) when more than
  // max_buffered_bytes would be pending. Real-time safe.
  bool Feed(const std::uint8_t* data, std::size_t n) noexcept;
  // The next event from the bytes fed so far. After kError the decoder stays in
  // error until Reset(); error() says what and where ("byte 40: ...").
  DecodeStatus Next(DecodeEvent* event);

  // The stream ended (end of file, the peer closed): true when it ended between
  // packets. False, with error() naming the offset and what was cut ("byte 243: the
  // stream ends inside sample 0x40 'leap2extctrl' (20 bytes of it)"), when bytes of
  // an incomplete packet are pending or when there were no bytes at all. Call after
  // Next() returned kNeedMore; not real-time.
  bool Finish();

  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  std::optional<Version> version() const { return version_; }
  std::size_t bytes_consumed() const { return consumed_total_; }
  // The declaration under `index`, or nullptr.
  const SampleDecl* Find(std::uint32_t index) const;
  // The index a sample of this name and type was declared under.
  std::optional<std::uint32_t> IndexOf(const SampleDecl& decl) const;

 private:
  struct Declared {
    std::uint32_t index = 0;
    SampleDecl decl;
    Value value;
    std::size_t min_bytes = 0;
  };
  DecodeStatus Fail(std::size_t offset, const std::string& what);
  DecodeStatus DetectVersion(DecodeEvent* event);
  Declared* FindMutable(std::uint32_t index);
  const internal::TypeDefEntry* FindTypeDef(std::uint32_t index) const;

  std::optional<Version> expect_;
  DecoderLimits limits_;
  std::optional<Version> version_;
  std::vector<std::uint8_t> buf_;
  std::size_t head_ = 0;             // first unconsumed byte in buf_
  std::size_t consumed_total_ = 0;   // stream offset of buf_[head_]
  std::vector<Declared> declared_;
  std::vector<internal::TypeDefEntry> typedefs_;
  bool failed_ = false;
  std::string error_;
};

}  // namespace handjog::labcomm
