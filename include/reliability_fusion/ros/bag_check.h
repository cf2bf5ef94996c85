// A structural check of a ROS bag (format 2.0) before rosbag reads it. rosbag trusts the offsets
// and lengths in the file: a corrupt index offset, record header or field length makes it read
// past its buffers (and ros::Header::parse past a header's end), i.e. crash, on a damaged bag.
// This check walks every record rosbag's reader parses when it opens the bag (file header,
// connections, chunk infos, chunk headers, index records) and, for the messages of one topic, the
// records inside their (decompressed) chunks, with every length checked against the file and the
// chunk. A bag that passes can be opened and its topic read by rosbag without reading out of bounds.
#pragma once

#include <cstdint>
#include <string>

namespace reliability_fusion
{

/// Chunks larger than this (uncompressed) are refused: 1 GiB and 64 MiB (rosbag's default chunk
/// is 768 KiB; one chunk holds a cloud of the readers' 1 GiB limit).
constexpr std::uint64_t kMaxBagChunkBytes = (1ULL << 30) + (1ULL << 26);

/// Throws std::runtime_error "cannot read the bag 'PATH': ..." saying what is wrong, unless PATH is
/// a regular file holding a well-formed, indexed ROS bag 2.0 whose records rosbag reads on open,
/// and whose `topic` messages, are all inside their bounds. Nothing is said about other topics'
/// message records (they are not read) or about the messages' contents (serialized_checks.h).
void checkBagFile(const std::string& path, const std::string& topic);

}  // namespace reliability_fusion
