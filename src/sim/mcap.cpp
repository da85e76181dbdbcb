#include "pedgait/sim/mcap.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <tuple>

namespace pedgait {

namespace {

constexpr std::string_view kMagic("\x89MCAP0\r\n", 8);

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// little-endian fields
template <class T>
void put(std::string& s, T v) {
  for (std::size_t k = 0; k < sizeof(T); ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
}
void put_string(std::string& s, std::string_view v) {
  put<std::uint32_t>(s, static_cast<std::uint32_t>(v.size()));
  s += v;
}
void put_map(std::string& s, const std::map<std::string, std::string>& m) {
  std::string body;
  for (const auto& [k, v] : m) {
    put_string(body, k);
    put_string(body, v);
  }
  put<std::uint32_t>(s, static_cast<std::uint32_t>(body.size()));
  s += body;
}
std::string record(std::uint8_t opcode, const std::string& content) {
  std::string r;
  r += static_cast<char>(opcode);
  put<std::uint64_t>(r, content.size());
  return r + content;
}

std::array<std::uint32_t, 256> crc_table() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = crc_table();
  crc = ~crc;
  for (const char ch : bytes) crc = table[(crc ^ static_cast<std::uint8_t>(ch)) & 0xff] ^ (crc >> 8);
  return ~crc;
}

McapWriter::McapWriter(std::ostream& out, std::string_view profile, std::string_view library)
    : out_(out) {
  out_.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  offset_ += kMagic.size();
  std::string h;
  put_string(h, profile);
  put_string(h, library);
  write_record(kHeader, h);
}

void McapWriter::write_record(std::uint8_t opcode, const std::string& content) {
  const std::string r = record(opcode, content);
  out_.write(r.data(), static_cast<std::streamsize>(r.size()));
  offset_ += r.size();
}

std::uint16_t McapWriter::add_schema(std::string_view name, std::string_view encoding,
                                     std::string_view data) {
  flush_chunk();  // a reader reading in order meets the schema before its messages
  const auto id = static_cast<std::uint16_t>(schemas_.size() + 1);
  std::string s;
  put<std::uint16_t>(s, id);
  put_string(s, name);
  put_string(s, encoding);
  put_string(s, data);  // bytes: u32 length prefix, like a string
  write_record(kSchema, s);
  schemas_.push_back(s);
  return id;
}

std::uint16_t McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                      std::string_view message_encoding,
                                      const std::map<std::string, std::string>& metadata) {
  flush_chunk();
  const auto id = static_cast<std::uint16_t>(channels_.size() + 1);
  std::string c;
  put<std::uint16_t>(c, id);
  put<std::uint16_t>(c, schema_id);
  put_string(c, topic);
  put_string(c, message_encoding);
  put_map(c, metadata);
  write_record(kChannel, c);
  channels_.push_back(c);
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::add_message(std::uint16_t channel_id, std::uint64_t log_time,
                             std::uint64_t publish_time, std::string_view data) {
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument("McapWriter: no channel " + std::to_string(channel_id));
  }
  if (chunk_.empty()) {
    chunk_start_ = log_time;
    chunk_end_ = log_time;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  // the message record, straight into the chunk
  chunk_ += static_cast<char>(kMessage);
  put<std::uint64_t>(chunk_, 2 + 4 + 8 + 8 + data.size());
  put<std::uint16_t>(chunk_, channel_id);
  put<std::uint32_t>(chunk_, sequence_[channel_id]++);
  put<std::uint64_t>(chunk_, log_time);
  put<std::uint64_t>(chunk_, publish_time);
  chunk_ += data;
  if (messages_ == 0) first_time_ = log_time;
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  ++messages_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= kChunkSize) flush_chunk();
}

void McapWriter::flush_chunk() {
  if (chunk_.empty()) return;
  ChunkIndex ci{};
  ci.start_time = chunk_start_;
  ci.end_time = chunk_end_;
  ci.offset = offset_;
  ci.size = chunk_.size();
  std::string c;
  put<std::uint64_t>(c, chunk_start_);
  put<std::uint64_t>(c, chunk_end_);
  put<std::uint64_t>(c, chunk_.size());  // uncompressed size
  put<std::uint32_t>(c, crc32(chunk_));
  put_string(c, "");  // no compression
  put<std::uint64_t>(c, chunk_.size());
  // the record's head, then the records as they are (no copy)
  std::string head;
  head += static_cast<char>(kChunk);
  put<std::uint64_t>(head, c.size() + chunk_.size());
  head += c;
  out_.write(head.data(), static_cast<std::streamsize>(head.size()));
  out_.write(chunk_.data(), static_cast<std::streamsize>(chunk_.size()));
  offset_ += head.size() + chunk_.size();
  ci.length = offset_ - ci.offset;
  // one message index per channel in the chunk, right after it
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ci.index_offsets[channel] = offset_;
    std::string mi;
    put<std::uint16_t>(mi, channel);
    put<std::uint32_t>(mi, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [time, at] : entries) {
      put<std::uint64_t>(mi, time);
      put<std::uint64_t>(mi, at);
    }
    write_record(kMessageIndex, mi);
  }
  ci.index_length = offset_ - index_start;
  chunks_.push_back(ci);
  chunk_.clear();
  chunk_.reserve(kChunkSize + (kChunkSize >> 4));
  chunk_index_.clear();
}

void McapWriter::add_attachment(std::string_view name, std::string_view media_type,
                                std::uint64_t log_time, std::uint64_t create_time,
                                std::string_view data) {
  flush_chunk();
  std::string a;
  put<std::uint64_t>(a, log_time);
  put<std::uint64_t>(a, create_time);
  put_string(a, name);
  put_string(a, media_type);
  put<std::uint64_t>(a, data.size());
  a += data;
  put<std::uint32_t>(a, crc32(a));  // of the fields before it
  const std::uint64_t at = offset_;
  write_record(kAttachment, a);
  std::string ix;
  put<std::uint64_t>(ix, at);
  put<std::uint64_t>(ix, offset_ - at);
  put<std::uint64_t>(ix, log_time);
  put<std::uint64_t>(ix, create_time);
  put<std::uint64_t>(ix, data.size());
  put_string(ix, name);
  put_string(ix, media_type);
  attachment_index_.push_back(ix);
}

void McapWriter::add_metadata(std::string_view name,
                              const std::map<std::string, std::string>& metadata) {
  flush_chunk();
  std::string m;
  put_string(m, name);
  put_map(m, metadata);
  const std::uint64_t at = offset_;
  write_record(kMetadata, m);
  std::string ix;
  put<std::uint64_t>(ix, at);
  put<std::uint64_t>(ix, offset_ - at);
  put_string(ix, name);
  metadata_index_.push_back(ix);
}

void McapWriter::finish() {
  if (finished_) return;
  finished_ = true;
  flush_chunk();
  std::string end;
  put<std::uint32_t>(end, 0);  // no CRC of the data section
  write_record(kDataEnd, end);

  // the summary, in groups of one record type, each group's place in the summary offsets
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::tuple<std::uint8_t, std::uint64_t, std::uint64_t>> groups;
  const auto group = [&](std::uint8_t opcode, const std::vector<std::string>& contents) {
    if (contents.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const std::string& c : contents) summary += record(opcode, c);
    groups.emplace_back(opcode, start, summary_start + summary.size() - start);
  };
  group(kSchema, schemas_);
  group(kChannel, channels_);
  {
    std::string s;
    put<std::uint64_t>(s, messages_);
    put<std::uint16_t>(s, static_cast<std::uint16_t>(schemas_.size()));
    put<std::uint32_t>(s, static_cast<std::uint32_t>(channels_.size()));
    put<std::uint32_t>(s, static_cast<std::uint32_t>(attachment_index_.size()));
    put<std::uint32_t>(s, static_cast<std::uint32_t>(metadata_index_.size()));
    put<std::uint32_t>(s, static_cast<std::uint32_t>(chunks_.size()));
    put<std::uint64_t>(s, messages_ ? first_time_ : 0);
    put<std::uint64_t>(s, messages_ ? last_time_ : 0);
    put<std::uint32_t>(s, static_cast<std::uint32_t>(channel_counts_.size() * 10));
    for (const auto& [channel, count] : channel_counts_) {
      put<std::uint16_t>(s, channel);
      put<std::uint64_t>(s, count);
    }
    group(kStatistics, {s});
  }
  std::vector<std::string> chunk_records;
  for (const ChunkIndex& ci : chunks_) {
    std::string c;
    put<std::uint64_t>(c, ci.start_time);
    put<std::uint64_t>(c, ci.end_time);
    put<std::uint64_t>(c, ci.offset);
    put<std::uint64_t>(c, ci.length);
    put<std::uint32_t>(c, static_cast<std::uint32_t>(ci.index_offsets.size() * 10));
    for (const auto& [channel, at] : ci.index_offsets) {
      put<std::uint16_t>(c, channel);
      put<std::uint64_t>(c, at);
    }
    put<std::uint64_t>(c, ci.index_length);
    put_string(c, "");
    put<std::uint64_t>(c, ci.size);  // compressed size: uncompressed
    put<std::uint64_t>(c, ci.size);
    chunk_records.push_back(c);
  }
  group(kChunkIndex, chunk_records);
  group(kAttachmentIndex, attachment_index_);
  group(kMetadataIndex, metadata_index_);
  const std::uint64_t offsets_start = summary_start + summary.size();
  for (const auto& [opcode, start, length] : groups) {
    std::string o;
    o += static_cast<char>(opcode);
    put<std::uint64_t>(o, start);
    put<std::uint64_t>(o, length);
    summary += record(kSummaryOffset, o);
  }
  // the footer: its CRC covers the summary and the footer's fields before it
  std::string footer;
  put<std::uint64_t>(footer, summary_start);
  put<std::uint64_t>(footer, offsets_start);
  std::string covered = summary;
  covered += static_cast<char>(kFooter);
  std::string len;
  put<std::uint64_t>(len, 8 + 8 + 4);
  covered += len;
  covered += footer;
  put<std::uint32_t>(footer, crc32(covered));
  out_.write(summary.data(), static_cast<std::streamsize>(summary.size()));
  offset_ += summary.size();
  write_record(kFooter, footer);
  out_.write(kMagic.data(), static_cast<std::streamsize>(kMagic.size()));
  offset_ += kMagic.size();
  out_.flush();
}

}  // namespace pedgait
