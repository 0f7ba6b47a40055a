#include "log/mcap_writer.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "core/errors.h"
#include "log/crc32.h"
#include "log/mcap_records.h"

namespace handjog::log {
namespace {

// zstd's level 1 (rosbag2's zstd_fast): on a run log's 1 MiB chunks of JSON it is
// both quicker and smaller than the library's default 3 (the failing fixture's
// 10.8 MB: 9.35x at 409 MB/s against 8.55x at 246 MB/s, `zstd -b1 -e3 -B1MiB`)
constexpr int kZstdLevel = 1;

}  // namespace

using namespace internal;

McapCompression ParseMcapCompression(const std::string& name, const std::string& what) {
  if (name == "none") return McapCompression::kNone;
  if (name == "zstd") return McapCompression::kZstd;
  if (name == "lz4") return McapCompression::kLz4;
  throw InputError(what + ": unknown compression '" + name + "' (expected none, zstd or lz4)");
}

std::string_view McapCompressionName(McapCompression compression) {
  switch (compression) {
    case McapCompression::kZstd: return "zstd";
    case McapCompression::kLz4: return "lz4";
    case McapCompression::kNone: break;
  }
  return "";
}

McapWriter::McapWriter(const std::string& path, const McapOptions& options)
    : path_(path), tmp_path_(path + ".tmp"), options_(options) {
  if (options_.chunk_size == 0) options_.chunk_size = 1;
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError(path_, 0, std::string("cannot write the MCAP file: ") + std::strerror(errno));
  }
  // the compressor's context once, so chunks reuse its tables
  if (options_.compression == McapCompression::kZstd) {
    zstd_ = ZSTD_createCCtx();
  } else if (options_.compression == McapCompression::kLz4) {
    LZ4F_cctx* c = nullptr;
    if (!LZ4F_isError(LZ4F_createCompressionContext(&c, LZ4F_VERSION))) lz4_ = c;
  }
  if ((options_.compression == McapCompression::kZstd && zstd_ == nullptr) ||
      (options_.compression == McapCompression::kLz4 && lz4_ == nullptr)) {
    Abandon();
    throw EnvironmentError(path_ + ": cannot create the " +
                           std::string(McapCompressionName(options_.compression)) +
                           " compressor");
  }
  chunk_.reserve(options_.chunk_size + 4096);
  // magic, then the Header record
  data_crc_ = Crc32Init();
  scratch_.assign(kMagic);
  const std::size_t at = BeginRecord(scratch_, kHeader);
  PutString(scratch_, options_.profile);
  PutString(scratch_, options_.library);
  EndRecord(scratch_, at);
  try {
    WriteOut(scratch_);
  } catch (...) {
    Abandon();
    throw;
  }
}

McapWriter::~McapWriter() {
  if (closed_) return;
  try {
    Close();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";  // Close() has removed the .tmp
  }
}

void McapWriter::FreeCompressors() noexcept {
  if (zstd_ != nullptr) ZSTD_freeCCtx(static_cast<ZSTD_CCtx*>(zstd_));
  if (lz4_ != nullptr) LZ4F_freeCompressionContext(static_cast<LZ4F_cctx*>(lz4_));
  zstd_ = nullptr;
  lz4_ = nullptr;
}

void McapWriter::CheckOpen(const char* what) const {
  if (closed_) throw std::logic_error(std::string("McapWriter::") + what + " after Close()");
}

std::uint16_t McapWriter::AddSchema(std::string_view name, std::string_view encoding,
                                    std::string_view data) {
  CheckOpen("AddSchema");
  if (schemas_.size() >= 0xFFFEu) throw std::logic_error("McapWriter: too many schemas");
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  std::string r;
  const std::size_t at = BeginRecord(r, kSchema);
  PutU16(r, id);
  PutString(r, name);
  PutString(r, encoding);
  PutString(r, data);  // Bytes with a u32 length, as String
  EndRecord(r, at);
  schemas_.push_back(std::move(r));
  chunk_has_schema_.push_back(0);
  return id;
}

std::uint16_t McapWriter::AddChannel(std::uint16_t schema_id, std::string_view topic,
                                     std::string_view message_encoding,
                                     const std::map<std::string, std::string>& metadata) {
  CheckOpen("AddChannel");
  if (schema_id > schemas_.size()) {
    throw std::logic_error("McapWriter::AddChannel: unknown schema id " + std::to_string(schema_id));
  }
  if (channels_.size() >= 0xFFFFu) throw std::logic_error("McapWriter: too many channels");
  const auto id = static_cast<std::uint16_t>(channels_.size());
  ChannelInfo c;
  const std::size_t at = BeginRecord(c.record, kChannel);
  PutU16(c.record, id);
  PutU16(c.record, schema_id);
  PutString(c.record, topic);
  PutString(c.record, message_encoding);
  const std::size_t map_at = BeginPrefixed(c.record);
  for (const auto& [k, v] : metadata) {  // std::map: keys in order
    PutString(c.record, k);
    PutString(c.record, v);
  }
  EndPrefixed(c.record, map_at);
  EndRecord(c.record, at);
  c.schema_id = schema_id;
  channels_.push_back(std::move(c));
  chunk_has_channel_.push_back(0);
  return id;
}

void McapWriter::Write(std::uint16_t channel_id, std::uint64_t log_time_ns,
                       std::uint64_t publish_time_ns, std::string_view data) {
  CheckOpen("Write");
  if (channel_id >= channels_.size()) {
    throw std::logic_error("McapWriter::Write: unknown channel id " + std::to_string(channel_id));
  }
  ChannelInfo& c = channels_[channel_id];
  // the chunk carries the schema and channel its messages need
  if (c.schema_id != 0 && !chunk_has_schema_[c.schema_id - 1]) {
    chunk_.append(schemas_[c.schema_id - 1]);
    chunk_has_schema_[c.schema_id - 1] = 1;
  }
  if (!chunk_has_channel_[channel_id]) {
    chunk_.append(c.record);
    chunk_has_channel_[channel_id] = 1;
  }
  // the Message record, indexed by its offset in the uncompressed chunk
  c.index.emplace_back(log_time_ns, chunk_.size());
  PutU8(chunk_, kMessage);
  PutU64(chunk_, kMessageFixed + data.size());
  PutU16(chunk_, channel_id);
  PutU32(chunk_, ++c.sequence);
  PutU64(chunk_, log_time_ns);
  PutU64(chunk_, publish_time_ns);
  chunk_.append(data);
  // the time ranges of the chunk and of the file
  if (chunk_messages_ == 0 || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (chunk_messages_ == 0 || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns < start_ns_) start_ns_ = log_time_ns;
  if (message_count_ == 0 || log_time_ns > end_ns_) end_ns_ = log_time_ns;
  ++chunk_messages_;
  ++c.message_count;
  ++message_count_;
  if (chunk_.size() >= options_.chunk_size) FlushChunk();
}

void McapWriter::AddMetadata(std::string_view name,
                             const std::map<std::string, std::string>& kv) {
  CheckOpen("AddMetadata");
  // straight into the data section (Metadata never sits inside a chunk)
  std::string r;
  const std::size_t at = BeginRecord(r, kMetadata);
  PutString(r, name);
  const std::size_t map_at = BeginPrefixed(r);
  for (const auto& [k, v] : kv) {
    PutString(r, k);
    PutString(r, v);
  }
  EndPrefixed(r, map_at);
  EndRecord(r, at);
  const std::uint64_t offset = offset_;
  WriteOut(r);
  // its index for the summary: offset, length, name
  const std::size_t idx = BeginRecord(metadata_index_records_, kMetadataIndex);
  PutU64(metadata_index_records_, offset);
  PutU64(metadata_index_records_, r.size());
  PutString(metadata_index_records_, name);
  EndRecord(metadata_index_records_, idx);
  ++metadata_count_;
}

void McapWriter::FlushChunk() {
  if (chunk_.empty()) return;
  // compress the records (or not)
  std::string_view records = chunk_;
  if (options_.compression == McapCompression::kZstd) {
    compressed_.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compressCCtx(static_cast<ZSTD_CCtx*>(zstd_), compressed_.data(),
                                            compressed_.size(), chunk_.data(), chunk_.size(),
                                            kZstdLevel);
    if (ZSTD_isError(n)) {
      throw EnvironmentError(path_ + ": zstd compression failed: " + ZSTD_getErrorName(n));
    }
    compressed_.resize(n);
    records = compressed_;
  } else if (options_.compression == McapCompression::kLz4) {
    // one frame through the reused context: begin, the records, end
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = chunk_.size();
    auto* cctx = static_cast<LZ4F_cctx*>(lz4_);
    compressed_.resize(LZ4F_HEADER_SIZE_MAX + LZ4F_compressBound(chunk_.size(), &prefs));
    std::size_t n = LZ4F_compressBegin(cctx, compressed_.data(), compressed_.size(), &prefs);
    if (!LZ4F_isError(n)) {
      const std::size_t k = LZ4F_compressUpdate(cctx, compressed_.data() + n, compressed_.size() - n,
                                                chunk_.data(), chunk_.size(), nullptr);
      n = LZ4F_isError(k) ? k : n + k;
    }
    if (!LZ4F_isError(n)) {
      const std::size_t k = LZ4F_compressEnd(cctx, compressed_.data() + n, compressed_.size() - n, nullptr);
      n = LZ4F_isError(k) ? k : n + k;
    }
    if (LZ4F_isError(n)) {
      throw EnvironmentError(path_ + ": lz4 compression failed: " + LZ4F_getErrorName(n));
    }
    compressed_.resize(n);
    records = compressed_;
  }
  const std::string_view compression = McapCompressionName(options_.compression);
  // the Chunk record: times, sizes, CRC of the uncompressed records, then the records
  const std::uint64_t chunk_offset = offset_;
  scratch_.clear();
  PutU8(scratch_, kChunk);
  PutU64(scratch_, 8 + 8 + 8 + 4 + 4 + compression.size() + 8 + records.size());
  PutU64(scratch_, chunk_messages_ ? chunk_start_ns_ : 0);
  PutU64(scratch_, chunk_messages_ ? chunk_end_ns_ : 0);
  PutU64(scratch_, chunk_.size());
  PutU32(scratch_, Crc32(chunk_));
  PutString(scratch_, compression);
  PutU64(scratch_, records.size());
  WriteOut(scratch_);
  WriteOut(records);
  const std::uint64_t chunk_length = offset_ - chunk_offset;

  // one MessageIndex per channel with messages in the chunk, in channel order; the
  // ChunkIndex for the summary lists where each one starts
  const std::uint64_t indexes_offset = offset_;
  scratch_.clear();
  const std::size_t ci = BeginRecord(chunk_index_records_, kChunkIndex);
  PutU64(chunk_index_records_, chunk_messages_ ? chunk_start_ns_ : 0);
  PutU64(chunk_index_records_, chunk_messages_ ? chunk_end_ns_ : 0);
  PutU64(chunk_index_records_, chunk_offset);
  PutU64(chunk_index_records_, chunk_length);
  const std::size_t offsets_at = BeginPrefixed(chunk_index_records_);
  for (std::size_t id = 0; id < channels_.size(); ++id) {
    auto& index = channels_[id].index;
    if (index.empty()) continue;
    PutU16(chunk_index_records_, static_cast<std::uint16_t>(id));
    PutU64(chunk_index_records_, indexes_offset + scratch_.size());
    const std::size_t at = BeginRecord(scratch_, kMessageIndex);
    PutU16(scratch_, static_cast<std::uint16_t>(id));
    PutU32(scratch_, static_cast<std::uint32_t>(index.size() * 16));
    for (const auto& [t, off] : index) {
      PutU64(scratch_, t);
      PutU64(scratch_, off);
    }
    EndRecord(scratch_, at);
    index.clear();  // keeps its capacity for the next chunk
  }
  EndPrefixed(chunk_index_records_, offsets_at);
  PutU64(chunk_index_records_, scratch_.size());  // message_index_length
  PutString(chunk_index_records_, compression);
  PutU64(chunk_index_records_, records.size());
  PutU64(chunk_index_records_, chunk_.size());
  EndRecord(chunk_index_records_, ci);
  WriteOut(scratch_);
  ++chunk_count_;

  // the next chunk starts empty, with every buffer's capacity kept
  chunk_.clear();
  chunk_messages_ = 0;
  std::fill(chunk_has_schema_.begin(), chunk_has_schema_.end(), 0);
  std::fill(chunk_has_channel_.begin(), chunk_has_channel_.end(), 0);
}

void McapWriter::WriteOut(std::string_view bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw EnvironmentError(tmp_path_ + ": write failed: " + std::strerror(errno));
  }
  if (!closed_) data_crc_ = Crc32Update(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

void McapWriter::Close() {
  if (closed_) return;
  try {
    FlushChunk();
    // channels that never had a message (and their schemas) are declared in the data
    // section too, so a streaming reader knows them as well as the summary does
    std::vector<char> schema_written(schemas_.size(), 0);
    for (const ChannelInfo& c : channels_) {
      if (c.message_count != 0 && c.schema_id != 0) schema_written[c.schema_id - 1] = 1;
    }
    for (const ChannelInfo& c : channels_) {
      if (c.message_count != 0) continue;
      if (c.schema_id != 0 && !schema_written[c.schema_id - 1]) {
        WriteOut(schemas_[c.schema_id - 1]);
        schema_written[c.schema_id - 1] = 1;
      }
      WriteOut(c.record);
    }
    // schemas no channel uses, likewise
    for (std::size_t i = 0; i < schemas_.size(); ++i) {
      if (!schema_written[i]) WriteOut(schemas_[i]);
    }

    // DataEnd with the CRC of everything before it (magic and header included, as
    // the MCAP project's own writers compute it)
    scratch_.clear();
    PutU8(scratch_, kDataEnd);
    PutU64(scratch_, 4);
    PutU32(scratch_, Crc32Final(data_crc_));
    WriteOut(scratch_);
    closed_ = true;  // the data section is complete: no more data CRC

    // the summary: one group per record kind, each remembered for its SummaryOffset
    const std::uint64_t summary_start = offset_;
    std::string summary;
    std::string offsets;
    auto group = [&](Opcode op, const std::string& records) {
      if (records.empty()) return;
      PutU8(offsets, kSummaryOffset);
      PutU64(offsets, 1 + 8 + 8);
      PutU8(offsets, op);
      PutU64(offsets, summary_start + summary.size());
      PutU64(offsets, records.size());
      summary.append(records);
    };
    std::string schemas;
    for (const std::string& s : schemas_) schemas.append(s);
    group(kSchema, schemas);
    std::string channels;
    for (const ChannelInfo& c : channels_) channels.append(c.record);
    group(kChannel, channels);
    std::string stats;
    const std::size_t st = BeginRecord(stats, kStatistics);
    PutU64(stats, message_count_);
    PutU16(stats, static_cast<std::uint16_t>(schemas_.size()));
    PutU32(stats, static_cast<std::uint32_t>(channels_.size()));
    PutU32(stats, 0);  // attachments
    PutU32(stats, metadata_count_);
    PutU32(stats, chunk_count_);
    PutU64(stats, message_count_ ? start_ns_ : 0);
    PutU64(stats, message_count_ ? end_ns_ : 0);
    const std::size_t counts_at = BeginPrefixed(stats);
    for (std::size_t id = 0; id < channels_.size(); ++id) {
      PutU16(stats, static_cast<std::uint16_t>(id));
      PutU64(stats, channels_[id].message_count);
    }
    EndPrefixed(stats, counts_at);
    EndRecord(stats, st);
    group(kStatistics, stats);
    group(kChunkIndex, chunk_index_records_);
    group(kMetadataIndex, metadata_index_records_);
    const std::uint64_t summary_offset_start = summary_start + summary.size();

    // the footer; its CRC covers the summary, the offsets and the footer up to itself
    std::string tail = std::move(summary);
    tail.append(offsets);
    PutU8(tail, kFooter);
    PutU64(tail, kFooterContent);
    PutU64(tail, summary_start);
    PutU64(tail, summary_offset_start);
    PutU32(tail, Crc32(tail));
    tail.append(kMagic);
    WriteOut(tail);

    // on disk, then under the final name
    if (std::fflush(file_) != 0) {
      throw EnvironmentError(tmp_path_ + ": write failed: " + std::strerror(errno));
    }
    const int rc = std::fclose(file_);
    file_ = nullptr;
    if (rc != 0) throw EnvironmentError(tmp_path_ + ": close failed: " + std::strerror(errno));
    if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
      throw EnvironmentError(path_ + ": cannot rename " + tmp_path_ + ": " + std::strerror(errno));
    }
    FreeCompressors();
  } catch (...) {
    Abandon();
    throw;
  }
}

void McapWriter::Abandon() noexcept {
  closed_ = true;
  FreeCompressors();
  if (file_ != nullptr) {
    std::fclose(file_);
    file_ = nullptr;
  }
  std::remove(tmp_path_.c_str());
}

}  // namespace handjog::log
