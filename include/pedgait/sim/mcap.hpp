// A writer of MCAP files (https://mcap.dev/spec, version 0): schemas, channels, messages in
// chunks with their message indexes, attachments and metadata, and a summary (schemas, channels,
// statistics, chunk, attachment and metadata indexes, summary offsets) so that readers can seek.
// Chunks are not compressed. Written for the runs' logs (docs/tools.md) and tested against a
// reader that is not ours (@mcap/core, viewer/tests/mcap.test.mjs).
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace pedgait {

// CRC-32 (IEEE 802.3, as zlib), continuing from `crc` (0 for a new sum).
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

class McapWriter {
 public:
  // Writes the magic and the header to `out` at once; `out` must stay alive until finish().
  explicit McapWriter(std::ostream& out, std::string_view profile = "",
                      std::string_view library = "pedgait");
  // ids from 1
  std::uint16_t add_schema(std::string_view name, std::string_view encoding,
                           std::string_view data);
  std::uint16_t add_channel(std::uint16_t schema_id, std::string_view topic,
                            std::string_view message_encoding,
                            const std::map<std::string, std::string>& metadata = {});
  // log_time, publish_time [ns]
  void add_message(std::uint16_t channel_id, std::uint64_t log_time, std::uint64_t publish_time,
                   std::string_view data);
  void add_attachment(std::string_view name, std::string_view media_type, std::uint64_t log_time,
                      std::uint64_t create_time, std::string_view data);
  void add_metadata(std::string_view name, const std::map<std::string, std::string>& metadata);
  // Flushes the last chunk and writes the data end, the summary and the footer.
  void finish();
  // bytes of the file so far, the open chunk's records included
  std::uint64_t size() const noexcept { return offset_ + chunk_.size(); }

  // records of a chunk before it is closed (about 1 MiB)
  static constexpr std::size_t kChunkSize = 1 << 20;

 private:
  struct ChunkIndex {
    std::uint64_t start_time, end_time, offset, length, index_length, size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
  };
  void write_record(std::uint8_t opcode, const std::string& content);
  void flush_chunk();

  std::ostream& out_;
  std::uint64_t offset_ = 0;  // bytes written
  std::vector<std::string> schemas_, channels_;  // their records' content, for the summary
  std::string chunk_;  // message records of the open chunk
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndex> chunks_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  std::uint64_t messages_ = 0, first_time_ = 0, last_time_ = 0;
  std::vector<std::string> attachment_index_, metadata_index_;
  bool finished_ = false;
};

}  // namespace pedgait
