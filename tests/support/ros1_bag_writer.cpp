#include "support/ros1_bag_writer.h"

#include <rosbag/bag.h>

#include <cstring>
#include <map>
#include <stdexcept>

namespace tofmpi::test {

/// A message whose type and bytes are known at run time.
struct RawMessage {
    std::string type, md5, definition;
    const std::vector<std::uint8_t>* bytes = nullptr;
};

} // namespace tofmpi::test

namespace ros::message_traits {
template <>
struct DataType<tofmpi::test::RawMessage> {
    static const char* value(const tofmpi::test::RawMessage& m) { return m.type.c_str(); }
};
template <>
struct MD5Sum<tofmpi::test::RawMessage> {
    static const char* value(const tofmpi::test::RawMessage& m) { return m.md5.c_str(); }
};
template <>
struct Definition<tofmpi::test::RawMessage> {
    static const char* value(const tofmpi::test::RawMessage& m) { return m.definition.c_str(); }
};
} // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<tofmpi::test::RawMessage> {
    template <typename Stream>
    static void write(Stream& s, const tofmpi::test::RawMessage& m)
    {
        if (!m.bytes->empty())
            std::memcpy(s.advance(std::uint32_t(m.bytes->size())), m.bytes->data(), m.bytes->size());
    }
    static std::uint32_t serializedLength(const tofmpi::test::RawMessage& m) { return std::uint32_t(m.bytes->size()); }
};
} // namespace ros::serialization

namespace tofmpi::test {

std::vector<std::uint8_t> imageMessage(const cv::Mat& m, const std::string& encoding, std::int64_t stampNs,
                                       RosEncoding enc)
{
    RosImage img;
    img.header.stampNs = stampNs;
    img.header.frameId = "tof";
    img.height = std::uint32_t(m.rows);
    img.width = std::uint32_t(m.cols);
    img.encoding = encoding;
    img.step = std::uint32_t(m.cols * m.elemSize());
    img.data = m.data;
    img.dataBytes = m.total() * m.elemSize();
    return encodeRosImage(img, enc);
}

struct Ros1BagWriter::Impl {
    rosbag::Bag bag;
};

Ros1BagWriter::Ros1BagWriter(const std::string& path, BagCompression compression) : impl_(std::make_unique<Impl>())
{
    impl_->bag.open(path, rosbag::bagmode::Write);
    impl_->bag.setCompression(compression == BagCompression::Bz2   ? rosbag::compression::BZ2
                              : compression == BagCompression::Lz4 ? rosbag::compression::LZ4
                                                                   : rosbag::compression::Uncompressed);
}

Ros1BagWriter::~Ros1BagWriter() = default;

void Ros1BagWriter::write(const std::string& topic, const std::string& type, std::int64_t timeNs,
                          const std::vector<std::uint8_t>& bytes)
{
    static const std::map<std::string, std::string> md5 = {
        {"sensor_msgs/Image", "060021388200f6f0f447d0fcd9c64743"},
        {"sensor_msgs/CameraInfo", "c9a58c1b0b154e0e6da7578cb991d214"},
        {"sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181"}};
    const auto it = md5.find(type);
    if (it == md5.end())
        throw std::invalid_argument("Ros1BagWriter: unknown type " + type);
    RawMessage m{type, it->second, "# " + type + " (serialized by tofmpi's test writer)\n", &bytes};
    ros::Time t;
    t.fromNSec(std::uint64_t(timeNs));
    impl_->bag.write(topic, t, m);
}

void Ros1BagWriter::close()
{
    impl_->bag.close();
}

} // namespace tofmpi::test
