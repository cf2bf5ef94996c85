#include "reliability_fusion/cloud/cloud_files.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <stdexcept>

#include <sys/stat.h>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

namespace reliability_fusion
{

namespace
{
[[noreturn]] void fail(const std::string& what)
{
  throw std::runtime_error(what);
}

bool endsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The size of a regular, non-empty file; "'PATH': ..." otherwise (a directory or a FIFO would make
// a stream reader loop or block).
std::uint64_t regularFileSize(const std::string& path)
{
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    fail("'" + path + "': no such file");
  if (S_ISDIR(st.st_mode))
    fail("'" + path + "' is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    fail("'" + path + "' is not a regular file (a FIFO, a socket or a device)");
  if (st.st_size <= 0)
    fail("'" + path + "': empty file");
  return static_cast<std::uint64_t>(st.st_size);
}

// A non-negative decimal integer of at most 18 digits, at most `max`.
bool parseCount(const std::string& s, std::uint64_t max, std::uint64_t& v)
{
  if (s.empty() || s.size() > 18 || s.find_first_not_of("0123456789") != std::string::npos)
    return false;
  v = std::strtoull(s.c_str(), nullptr, 10);
  return v <= max;
}

bool parseFinite(const std::string& s)
{
  char* end = nullptr;
  const double d = std::strtod(s.c_str(), &end);
  return !s.empty() && *end == '\0' && std::isfinite(d);
}

// The header's lines (to the end of the DATA line), tokenized.
class HeaderLines
{
public:
  HeaderLines(std::istream& in, std::uint64_t file_size)
  {
    head_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(file_size, kMaxPcdHeaderBytes)));
    in.read(&head_[0], static_cast<std::streamsize>(head_.size()));
    if (static_cast<std::size_t>(in.gcount()) != head_.size())
      fail("cannot read the header");
  }

  /// The next line that is not empty or a comment, split at spaces and tabs; the keyword is
  /// tokens[0]. Fails at the end of the header bytes.
  std::vector<std::string> next()
  {
    while (true)
    {
      const std::size_t end = head_.find('\n', pos_);
      if (end == std::string::npos)
        fail(pos_ == 0 ? "no PCD header (no line end in the first " + std::to_string(head_.size()) + " bytes)"
                       : "no DATA line in the first " + std::to_string(head_.size()) + " bytes");
      const std::string line = head_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      if (line.empty() || line[0] == '#')
        continue;
      for (const char ch : line)
      {
        const unsigned char c = static_cast<unsigned char>(ch);
        if ((c < 0x20 && c != '\t') || c > 0x7e)
          fail("line " + std::to_string(number_) + " has a control or non-ASCII byte (" + std::to_string(c) +
               "; PCD headers are ASCII with LF line ends)");
      }
      if (line[0] == ' ' || line[0] == '\t')
        fail("line " + std::to_string(number_) + " starts with a blank");
      std::vector<std::string> t;
      for (std::size_t i = 0; i < line.size();)
      {
        if (line[i] == ' ' || line[i] == '\t')
        {
          ++i;
          continue;
        }
        const std::size_t stop = line.find_first_of(" \t", i);
        t.push_back(line.substr(i, stop == std::string::npos ? std::string::npos : stop - i));
        i = stop == std::string::npos ? line.size() : stop;
      }
      return t;
    }
  }

  /// The next line must be KEYWORD VALUE...: its values (one at least).
  std::vector<std::string> expect(const std::string& keyword)
  {
    std::vector<std::string> t = next();
    if (t[0] != keyword)
      fail("line " + std::to_string(number_) + ": '" + t[0] + "' where " + keyword + " was expected" +
           (number_ == 1 ? " (not a PCD file?)" : ""));
    if (t.size() < 2)
      fail(keyword + " without a value");
    t.erase(t.begin());
    return t;
  }

  /// Like expect, but the line stays unread when it is another keyword.
  bool optional(const std::string& keyword, std::vector<std::string>& values)
  {
    const std::size_t pos = pos_, number = number_;
    values = next();
    if (values[0] != keyword)
    {
      pos_ = pos;
      number_ = number;
      return false;
    }
    if (values.size() < 2)
      fail(keyword + " without a value");
    values.erase(values.begin());
    return true;
  }

  std::uint64_t end() const { return pos_; }
  const std::string& bytes() const { return head_; }

private:
  std::string head_;
  std::size_t pos_ = 0, number_ = 0;
};

// FIELDS, SIZE, TYPE and COUNT: the fields, their offsets and the point step.
void readFields(HeaderLines& lines, PcdHeader& h)
{
  const auto names = lines.expect("FIELDS");
  if (names.size() > kMaxPcdFields)
    fail(std::to_string(names.size()) + " FIELDS (at most " + std::to_string(kMaxPcdFields) + ")");
  const auto sizes = lines.expect("SIZE");
  const auto types = lines.expect("TYPE");
  std::vector<std::string> counts(names.size(), "1");
  lines.optional("COUNT", counts);
  if (sizes.size() != names.size() || types.size() != names.size() || counts.size() != names.size())
    fail(std::to_string(names.size()) + " FIELDS but " + std::to_string(sizes.size()) + " SIZE, " +
         std::to_string(types.size()) + " TYPE and " + std::to_string(counts.size()) + " COUNT values");
  for (std::size_t i = 0; i < names.size(); ++i)
  {
    PcdField f;
    f.name = names[i];
    if (sizes[i] != "1" && sizes[i] != "2" && sizes[i] != "4" && sizes[i] != "8")
      fail("field " + f.name + ": SIZE '" + sizes[i] + "' is not 1, 2, 4 or 8");
    f.size = static_cast<unsigned>(sizes[i][0] - '0');
    if (types[i] != "I" && types[i] != "U" && types[i] != "F")
      fail("field " + f.name + ": TYPE '" + types[i] + "' is not I, U or F");
    f.type = types[i][0];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      fail("field " + f.name + ": TYPE F with SIZE " + sizes[i] + " (F is 4 or 8 bytes)");
    if (!parseCount(counts[i], kMaxPcdPointStep, f.count) || f.count == 0)
      fail("field " + f.name + ": COUNT '" + counts[i] + "' is not an integer in [1, " +
           std::to_string(kMaxPcdPointStep) + "]");
    f.offset = h.point_step;
    h.point_step += f.count * f.size;
    if (h.point_step > kMaxPcdPointStep)
      fail("more than " + std::to_string(kMaxPcdPointStep) + " bytes per point");
    for (int k = 0; k < 3; ++k)
      if (f.name == std::string(1, static_cast<char>('x' + k)))
      {
        if (h.xyz[k] >= 0)
          fail("two '" + f.name + "' fields");
        if (f.type != 'F' || f.count != 1)
          fail("field " + f.name + " is not one float (TYPE F, COUNT 1)");
        h.xyz[k] = static_cast<int>(i);
      }
    h.fields.push_back(f);
  }
  for (int k = 0; k < 3; ++k)
    if (h.xyz[k] < 0)
      fail(std::string("no '") + static_cast<char>('x' + k) + "' field");
}

std::uint64_t readDimension(HeaderLines& lines, const std::string& keyword)
{
  const auto v = lines.expect(keyword);
  std::uint64_t n = 0;
  if (v.size() != 1 || !parseCount(v[0], kMaxCloudPoints, n))
    fail(keyword + " '" + v[0] + "' is not an integer in [0, " + std::to_string(kMaxCloudPoints) + "]");
  return n;
}

// PCL's reader goes on reading header lines after DATA while they look like comments: a line it
// would then take for FIELDS, POINTS, DATA, ... would change the cloud behind this check's back.
void checkAfterData(std::istream& in, std::uint64_t offset)
{
  static const char* keywords[] = { "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH",
                                    "HEIGHT", "VIEWPOINT", "POINTS", "DATA" };
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  std::streambuf* b = in.rdbuf();
  while (true)
  {
    // one line: its first token's first 9 characters, as `stream >> token` would read them
    std::string token;
    bool empty = true, in_token = false, token_done = false;
    int c;
    while ((c = b->sbumpc()) != EOF && c != '\n')
    {
      empty = false;
      const bool space = c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r';
      if (token_done || (space && !in_token))
        continue;
      if (space)
      {
        token_done = true;
        continue;
      }
      in_token = true;
      if (token.size() < 9)
        token += static_cast<char>(c);
    }
    if (!empty)
    {
      if (token.rfind('#', 0) != 0 && token.rfind("VERSION", 0) != 0)
      {
        for (const char* k : keywords)
          if (token.rfind(k, 0) == 0)
            fail("the data starts with what PCL's reader takes for a header line ('" + token + "...')");
        return;
      }
    }
    if (c == EOF)
      return;
  }
}

void checkDataSize(std::istream& in, std::uint64_t file_size, PcdHeader& h)
{
  const std::uint64_t left = file_size - h.data_offset, bytes = h.points * h.point_step;
  if (h.points == 0)
    return;
  if (h.data == PcdData::Ascii)
  {
    std::uint64_t values = 0;
    for (const auto& f : h.fields)
      values += f.count;
    if (left + 1 < h.points * values * 2)
      fail(std::to_string(left) + " bytes of ascii data cannot hold " + std::to_string(h.points) + " points of " +
           std::to_string(values) + " values");
    return;
  }
  if (h.data == PcdData::Binary)
  {
    if (left < bytes)
      fail(std::to_string(left) + " bytes of binary data for " + std::to_string(h.points) + " points of " +
           std::to_string(h.point_step) + " bytes (truncated?)");
    return;
  }
  for (const auto& f : h.fields)
    if (f.name == "_")
      fail("a '_' padding field in binary_compressed data");
  std::uint8_t sizes[8];
  in.clear();
  in.seekg(static_cast<std::streamoff>(h.data_offset));
  if (left < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
    fail("binary_compressed data without its sizes");
  h.compressed_size = sizes[0] | sizes[1] << 8 | sizes[2] << 16 | static_cast<std::uint64_t>(sizes[3]) << 24;
  h.uncompressed_size = sizes[4] | sizes[5] << 8 | sizes[6] << 16 | static_cast<std::uint64_t>(sizes[7]) << 24;
  if (h.compressed_size > left - 8)
    fail("binary_compressed data of " + std::to_string(h.compressed_size) + " bytes in a file with " +
         std::to_string(left - 8) + " bytes left (truncated?)");
  if (h.uncompressed_size != bytes)
    fail("binary_compressed data of " + std::to_string(h.uncompressed_size) + " bytes uncompressed for " +
         std::to_string(h.points) + " points of " + std::to_string(h.point_step) + " bytes");
  if (h.uncompressed_size > h.compressed_size * kMaxLzfRatio)
    fail("binary_compressed data claims " + std::to_string(h.uncompressed_size) + " bytes from " +
         std::to_string(h.compressed_size) + " (LZF expands at most " + std::to_string(kMaxLzfRatio) + " times)");
}
}  // namespace

std::string cloudFormatFromName(const std::string& path)
{
  if (endsWith(path, ".pcd.bin"))
    return "nuscenes";
  if (endsWith(path, ".bin"))
    return "kitti";
  if (endsWith(path, ".pcd"))
    return "pcd";
  return "";
}

int floatsPerPoint(const std::string& format)
{
  if (format == "kitti")
    return 4;
  if (format == "nuscenes")
    return 5;
  throw std::invalid_argument("unknown raw cloud format '" + format + "' (kitti or nuscenes)");
}

std::vector<Eigen::Vector3f> readBinaryCloud(const std::string& path, int floats_per_point)
{
  if (floats_per_point < 3)
    throw std::invalid_argument("readBinaryCloud: floats_per_point must be >= 3");
  const std::uint64_t bytes = regularFileSize(path);
  const std::uint64_t point_bytes = static_cast<std::uint64_t>(floats_per_point) * 4;
  if (bytes % point_bytes != 0)
    fail("'" + path + "': " + std::to_string(bytes) + " bytes is not a whole number of " +
         std::to_string(point_bytes) + "-byte points");
  const std::uint64_t n = bytes / point_bytes;
  if (n > kMaxCloudPoints)
    fail("'" + path + "': " + std::to_string(n) + " points (at most " + std::to_string(kMaxCloudPoints) + ")");
  std::ifstream in(path, std::ios::binary);
  std::vector<char> data(static_cast<std::size_t>(bytes));
  if (!in || !in.read(data.data(), static_cast<std::streamsize>(bytes)))
    fail("cannot read '" + path + "'");
  std::vector<Eigen::Vector3f> points;
  points.reserve(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < n; ++i)
  {
    float xyz[3];
    std::memcpy(xyz, data.data() + i * static_cast<std::size_t>(point_bytes), sizeof(xyz));  // little-endian hosts
    points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  return points;
}

PcdHeader checkPcdHeader(std::istream& in, std::uint64_t file_size)
{
  if (file_size == 0)
    fail("empty file");
  HeaderLines lines(in, file_size);
  PcdHeader h;
  const auto version = lines.expect("VERSION");
  static const char* versions[] = { "0.7", ".7", "0.6", ".6", "0.5", ".5" };
  if (version.size() != 1 || std::none_of(std::begin(versions), std::end(versions),
                                          [&](const char* v) { return version[0] == v; }))
    fail("VERSION '" + version[0] + "' (0.5 to 0.7 are read)");
  readFields(lines, h);
  h.width = readDimension(lines, "WIDTH");
  h.height = readDimension(lines, "HEIGHT");
  std::vector<std::string> viewpoint;
  if (lines.optional("VIEWPOINT", viewpoint) &&
      (viewpoint.size() != 7 || !std::all_of(viewpoint.begin(), viewpoint.end(), parseFinite)))
    fail("VIEWPOINT is not 7 finite numbers (tx ty tz qw qx qy qz)");
  h.points = readDimension(lines, "POINTS");
  if (h.width * h.height != h.points)
    fail("WIDTH " + std::to_string(h.width) + " x HEIGHT " + std::to_string(h.height) + " is not POINTS " +
         std::to_string(h.points));
  if (h.points * h.point_step > kMaxCloudBytes)
    fail(std::to_string(h.points) + " points of " + std::to_string(h.point_step) + " bytes is more than " +
         std::to_string(kMaxCloudBytes) + " bytes");
  const auto data = lines.expect("DATA");
  if (data.size() != 1 || (data[0] != "ascii" && data[0] != "binary" && data[0] != "binary_compressed"))
    fail("DATA '" + data[0] + "' is not ascii, binary or binary_compressed");
  h.data = data[0] == "ascii" ? PcdData::Ascii : data[0] == "binary" ? PcdData::Binary : PcdData::BinaryCompressed;
  h.data_offset = lines.end();
  checkDataSize(in, file_size, h);
  checkAfterData(in, h.data_offset);
  return h;
}

std::vector<Eigen::Vector3f> pcdPoints(const PcdHeader& h, const std::vector<std::uint8_t>& data)
{
  if (data.size() != h.points * h.point_step)
    fail(std::to_string(data.size()) + " bytes of point data for " + std::to_string(h.points) + " points of " +
         std::to_string(h.point_step) + " bytes");
  std::vector<Eigen::Vector3f> points(static_cast<std::size_t>(h.points));
  for (int k = 0; k < 3; ++k)
  {
    const PcdField& f = h.fields[static_cast<std::size_t>(h.xyz[k])];
    const std::uint8_t* p = data.data() + f.offset;
    for (std::size_t i = 0; i < points.size(); ++i, p += h.point_step)
    {
      if (f.size == 4)
      {
        float v;
        std::memcpy(&v, p, 4);
        points[i][k] = v;
      }
      else
      {
        double v;
        std::memcpy(&v, p, 8);
        points[i][k] = static_cast<float>(v);
      }
    }
  }
  return points;
}

std::vector<Eigen::Vector3f> readPcdFile(const std::string& path)
{
  const std::uint64_t size = regularFileSize(path);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    fail("cannot read '" + path + "'");
  PcdHeader h;
  try
  {
    h = checkPcdHeader(in, size);
  }
  catch (const std::runtime_error& e)
  {
    fail("'" + path + "': not a PCD file this tool reads: " + e.what());
  }
  if (h.points == 0)
    return {};
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);  // one line of error, ours
  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  int read = -1;
  try
  {
    read = reader.read(path, cloud);
  }
  catch (const std::exception& e)  // PCL 1.11 throws std::out_of_range on a short ASCII row (a NUL in it)
  {
    fail("'" + path + "': PCL's PCD reader failed on its data (" + e.what() + ")");
  }
  if (read < 0)
    fail("'" + path + "': PCL's PCD reader refused its data (damaged or truncated?)");
  if (static_cast<std::uint64_t>(cloud.width) * cloud.height != h.points || cloud.point_step != h.point_step)
    fail("'" + path + "': PCL's PCD reader read another layout than its header says");
  try
  {
    return pcdPoints(h, cloud.data);
  }
  catch (const std::runtime_error& e)
  {
    fail("'" + path + "': " + e.what());
  }
}

}  // namespace reliability_fusion
