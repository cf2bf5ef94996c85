#include "reliability_fusion/ros/bag_check.h"

#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include <bzlib.h>
#include <roslz4/lz4s.h>
#include <sys/stat.h>

namespace reliability_fusion
{

namespace
{
using Fields = std::map<std::string, std::string>;

// rosbag's record ops
constexpr std::uint8_t kOpMessageDefinition = 0x01, kOpMessageData = 0x02, kOpFileHeader = 0x03, kOpIndex = 0x04,
                       kOpChunk = 0x05, kOpChunkInfo = 0x06, kOpConnection = 0x07;
// ros::Header::parse refuses longer fields
constexpr std::uint32_t kMaxHeaderField = 1000000;

[[noreturn]] void fail(const std::string& what)
{
  throw std::runtime_error(what);
}

std::uint32_t u32At(const std::uint8_t* p)
{
  std::uint32_t v;
  std::memcpy(&v, p, 4);  // little-endian, as rosbag writes
  return v;
}

// A record header as ros::Header::parse reads it, strictly: fields of a 4-byte length and
// "name=value", every byte inside the header.
Fields parseHeader(const std::uint8_t* p, std::uint64_t n, const std::string& where)
{
  Fields f;
  std::uint64_t i = 0;
  while (i < n)
  {
    if (n - i < 4)
      fail(where + ": a header field length is cut off");
    const std::uint32_t len = u32At(p + i);
    i += 4;
    if (len > kMaxHeaderField || len > n - i)
      fail(where + ": a header field of " + std::to_string(len) + " bytes in " + std::to_string(n - i) + " left");
    const std::string line(reinterpret_cast<const char*>(p + i), len);
    i += len;
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos)
      fail(where + ": a header field without '='");
    f[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return f;
}

// A required binary field of exactly sizeof(T) bytes (rosbag's readField).
template <class T>
T field(const Fields& f, const std::string& name, const std::string& where)
{
  const auto it = f.find(name);
  if (it == f.end() || it->second.size() != sizeof(T))
    fail(where + ": no '" + name + "' field of " + std::to_string(sizeof(T)) + " bytes");
  T v;
  std::memcpy(&v, it->second.data(), sizeof(T));
  return v;
}

std::string text(const Fields& f, const std::string& name, const std::string& where)
{
  const auto it = f.find(name);
  if (it == f.end() || it->second.empty())
    fail(where + ": no '" + name + "' field");
  return it->second;
}

void expectOp(const Fields& f, std::uint8_t op, const std::string& where)
{
  if (field<std::uint8_t>(f, "op", where) != op)
    fail(where + ": a record of another kind (op " + std::to_string(field<std::uint8_t>(f, "op", where)) + ")");
}

// The file, read at checked positions.
class BagFile
{
public:
  explicit BagFile(const std::string& path)
  {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
      fail("no such file");
    if (S_ISDIR(st.st_mode))
      fail("a directory, not a file");
    if (!S_ISREG(st.st_mode))
      fail("not a regular file (a FIFO, a socket or a device)");
    size_ = static_cast<std::uint64_t>(st.st_size);
    in_.open(path, std::ios::binary);
    if (!in_)
      fail("cannot open it");
  }

  std::uint64_t size() const { return size_; }

  std::vector<std::uint8_t> bytes(std::uint64_t pos, std::uint64_t n, const std::string& what)
  {
    if (pos > size_ || n > size_ - pos)
      fail(what + " at byte " + std::to_string(pos) + " needs " + std::to_string(n) + " bytes: the file ends at " +
           std::to_string(size_) + " (truncated?)");
    std::vector<std::uint8_t> b(static_cast<std::size_t>(n));
    in_.clear();
    in_.seekg(static_cast<std::streamoff>(pos));
    if (n > 0 && !in_.read(reinterpret_cast<char*>(b.data()), static_cast<std::streamsize>(n)))
      fail("cannot read " + what);
    return b;
  }

  std::uint32_t u32(std::uint64_t& pos, const std::string& what)
  {
    const auto b = bytes(pos, 4, what);
    pos += 4;
    return u32At(b.data());
  }

  /// A length-prefixed header at `pos` (rosbag's readHeader); `pos` moves past it.
  Fields header(std::uint64_t& pos, const std::string& what)
  {
    const std::uint32_t len = u32(pos, what);
    const auto b = bytes(pos, len, what);
    pos += len;
    return parseHeader(b.data(), len, what);
  }

private:
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

struct ChunkInfo
{
  std::uint64_t pos = 0;
  std::set<std::uint32_t> connections;  // rosbag keeps them in a map: one index record each
};

// The chunk's records as rosbag holds them in memory.
std::vector<std::uint8_t> chunkData(BagFile& file, std::uint64_t pos, const std::string& compression,
                                    std::uint32_t compressed, std::uint32_t uncompressed, const std::string& where)
{
  std::vector<std::uint8_t> raw = file.bytes(pos, compressed, where);
  if (compression == "none")
    return raw;  // rosbag uses the stored size
  if (compression != "bz2" && compression != "lz4")
    fail(where + ": unknown compression '" + compression + "'");
  if (uncompressed > kMaxBagChunkBytes)
    fail(where + ": " + std::to_string(uncompressed) + " bytes uncompressed (at most " +
         std::to_string(kMaxBagChunkBytes) + ")");
  std::vector<std::uint8_t> out(uncompressed > 0 ? uncompressed : 1);
  unsigned int size = uncompressed;
  const bool ok = compression == "bz2"
                      ? BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &size,
                                                   reinterpret_cast<char*>(raw.data()), compressed, 0, 0) == BZ_OK
                      : roslz4_buffToBuffDecompress(reinterpret_cast<char*>(raw.data()), compressed,
                                                    reinterpret_cast<char*>(out.data()), &size) == ROSLZ4_OK;
  if (!ok || size != uncompressed)
    fail(where + ": its " + compression + " data does not decompress to its " + std::to_string(uncompressed) + " bytes");
  out.resize(uncompressed);
  return out;
}

// rosbag's readMessageDataHeaderFromBuffer at `offset`, every length inside the chunk.
void checkMessageRecord(const std::vector<std::uint8_t>& chunk, std::uint64_t offset, const std::string& where)
{
  const std::uint64_t n = chunk.size();
  while (true)
  {
    if (offset > n || n - offset < 4)
      fail(where + ": a message offset " + std::to_string(offset) + " outside its chunk of " + std::to_string(n) +
           " bytes");
    const std::uint64_t len = u32At(chunk.data() + offset);
    if (len > n - offset - 4 || n - offset - 4 - len < 4)
      fail(where + ": a message record header of " + std::to_string(len) + " bytes beyond its chunk");
    const Fields f = parseHeader(chunk.data() + offset + 4, len, where + ", message record");
    const std::uint8_t op = field<std::uint8_t>(f, "op", where + ", message record");
    const std::uint64_t data = u32At(chunk.data() + offset + 4 + len);
    offset += 8 + len;
    if (op == kOpMessageDefinition || op == kOpConnection)
      continue;  // rosbag steps over their headers (not their data) to the next record
    if (op != kOpMessageData)
      fail(where + ": an index entry points at a record of op " + std::to_string(op) + ", not a message");
    if (data > n - offset)
      fail(where + ": message data of " + std::to_string(data) + " bytes beyond its chunk");
    return;
  }
}

// One chunk (its header at info.pos), the index records after it; the records of `wanted`
// connections inside its data.
void checkChunk(BagFile& file, const ChunkInfo& info, const std::map<std::uint32_t, std::string>& topics,
                const std::set<std::uint32_t>& wanted, std::size_t k)
{
  const std::string where = "chunk " + std::to_string(k);
  std::uint64_t pos = info.pos;
  const Fields h = file.header(pos, where);
  expectOp(h, kOpChunk, where);
  const std::string compression = text(h, "compression", where);
  const std::uint32_t uncompressed = field<std::uint32_t>(h, "size", where);
  const std::uint32_t compressed = file.u32(pos, where);
  const std::uint64_t data_pos = pos;
  pos += compressed;
  std::vector<std::uint32_t> offsets;
  for (std::size_t i = 0; i < info.connections.size(); ++i)
  {
    const std::string w = where + ", index record " + std::to_string(i);
    const Fields ih = file.header(pos, w);
    expectOp(ih, kOpIndex, w);
    if (field<std::uint32_t>(ih, "ver", w) != 1)
      fail(w + ": index version is not 1");
    const std::uint32_t connection = field<std::uint32_t>(ih, "conn", w);
    const std::uint64_t count = field<std::uint32_t>(ih, "count", w);
    file.u32(pos, w);  // its data length: rosbag reads `count` entries whatever it says
    if (!topics.count(connection))
      fail(w + ": an index of connection " + std::to_string(connection) + ", which the bag does not have");
    const auto entries = file.bytes(pos, count * 12, w);
    pos += count * 12;
    if (wanted.count(connection))
      for (std::uint64_t e = 0; e < count; ++e)
        offsets.push_back(u32At(entries.data() + e * 12 + 8));
  }
  if (offsets.empty())
    return;
  const auto chunk = chunkData(file, data_pos, compression, compressed, uncompressed, where);
  for (const std::uint32_t offset : offsets)
    checkMessageRecord(chunk, offset, where);
}

void checkBag(BagFile& file, const std::string& topic)
{
  static const char version[] = "#ROSBAG V2.0\n";
  const std::uint64_t start = sizeof(version) - 1;
  if (file.size() < start || std::memcmp(file.bytes(0, start, "the version line").data(), version, start) != 0)
    fail("not a ROS bag of format 2.0 (no '#ROSBAG V2.0' line)");
  std::uint64_t pos = start;
  const Fields fh = file.header(pos, "the file header");
  expectOp(fh, kOpFileHeader, "the file header");
  const std::uint64_t index = field<std::uint64_t>(fh, "index_pos", "the file header");
  const std::uint32_t connections = field<std::uint32_t>(fh, "conn_count", "the file header");
  const std::uint32_t chunks = field<std::uint32_t>(fh, "chunk_count", "the file header");
  if (index == 0)
    fail("an unindexed bag (was its recording cut off? 'rosbag reindex' repairs it)");
  // rosbag reads the connection and chunk info records in a row from index_pos
  std::map<std::uint32_t, std::string> topics;
  pos = index;
  for (std::uint32_t i = 0; i < connections; ++i)
  {
    const std::string w = "connection record " + std::to_string(i);
    const Fields h = file.header(pos, w);
    expectOp(h, kOpConnection, w);
    const std::uint32_t id = field<std::uint32_t>(h, "conn", w);
    const std::string name = text(h, "topic", w);
    file.header(pos, w + " (its connection header)");
    topics.emplace(id, name);  // rosbag keeps the first record of an id
  }
  std::vector<ChunkInfo> infos;
  for (std::uint32_t i = 0; i < chunks; ++i)
  {
    const std::string w = "chunk info record " + std::to_string(i);
    const Fields h = file.header(pos, w);
    expectOp(h, kOpChunkInfo, w);
    if (field<std::uint32_t>(h, "ver", w) != 1)
      fail(w + ": chunk info version is not 1");
    ChunkInfo info;
    info.pos = field<std::uint64_t>(h, "chunk_pos", w);
    field<std::uint64_t>(h, "start_time", w);
    field<std::uint64_t>(h, "end_time", w);
    const std::uint64_t count = field<std::uint32_t>(h, "count", w);
    file.u32(pos, w);  // its data length: rosbag reads `count` pairs whatever it says
    const auto pairs = file.bytes(pos, count * 8, w);
    pos += count * 8;
    for (std::uint64_t c = 0; c < count; ++c)
      info.connections.insert(u32At(pairs.data() + c * 8));
    if (info.pos < start)
      fail(w + ": a chunk at byte " + std::to_string(info.pos));
    infos.push_back(info);
  }
  std::set<std::uint32_t> wanted;
  for (const auto& t : topics)
    if (t.second == topic)
      wanted.insert(t.first);
  for (std::size_t k = 0; k < infos.size(); ++k)
    checkChunk(file, infos[k], topics, wanted, k);
}
}  // namespace

void checkBagFile(const std::string& path, const std::string& topic)
{
  try
  {
    BagFile file(path);
    checkBag(file, topic);
  }
  catch (const std::runtime_error& e)
  {
    fail("cannot read the bag '" + path + "': " + e.what());
  }
}

}  // namespace reliability_fusion
