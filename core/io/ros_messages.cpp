// sensor_msgs/Image, CameraInfo and PointCloud2 in ROS 1 serialization and in CDR. ROS 1: packed
// little-endian, strings and sequences as u32 length + elements, the header with a sequence
// number and time as u32 seconds + u32 nanoseconds. CDR (XCDR1, as rmw_fastrtps/cyclonedds write
// it): a 4-byte encapsulation header (00 01 little-endian, 00 00 big-endian), each primitive
// aligned to its size from the end of that header, strings with their NUL counted, and the header
// without a sequence number (int32 sec, uint32 nanosec).

#include "io/ros_messages.h"

#include "common/error.h"

#include <cstring>

namespace tofmpi {

namespace {

class Reader {
public:
    Reader(const std::uint8_t* b, std::size_t n, RosEncoding enc, const std::string& ctx)
        : b_(b), n_(n), cdr_(enc == RosEncoding::Cdr), ctx_(ctx)
    {
        if (cdr_) {
            need(4, "the CDR encapsulation header");
            if (b_[0] != 0 || (b_[1] != 0 && b_[1] != 1))
                fail("unknown CDR encapsulation " + std::to_string(b_[0]) + " " + std::to_string(b_[1]) +
                     " (expected 00 01 or 00 00)");
            swap_ = b_[1] == 0;
            pos_ = origin_ = 4;
        }
    }
    bool cdr() const { return cdr_; }
    [[noreturn]] void fail(const std::string& what) const
    {
        throwInputError(ctx_, "at byte " + std::to_string(pos_) + " of the message: " + what);
    }
    void need(std::size_t k, const char* what)
    {
        if (k > n_ - std::min(n_, pos_))
            fail(std::string("the message ends inside ") + what + " (" + std::to_string(n_) + " bytes)");
    }
    void align(std::size_t a)
    {
        if (cdr_)
            pos_ = origin_ + (pos_ - origin_ + a - 1) / a * a;
    }
    template <typename T>
    T get(const char* what)
    {
        align(sizeof(T));
        need(sizeof(T), what);
        std::uint8_t tmp[sizeof(T)];
        std::memcpy(tmp, b_ + pos_, sizeof(T));
        if (swap_)
            for (std::size_t i = 0; i < sizeof(T) / 2; ++i)
                std::swap(tmp[i], tmp[sizeof(T) - 1 - i]);
        T v;
        std::memcpy(&v, tmp, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string str(const char* what)
    {
        const std::uint32_t len = get<std::uint32_t>(what);
        need(len, what);
        std::size_t used = len;
        if (cdr_ && len > 0 && b_[pos_ + len - 1] == 0)
            --used; // the NUL CDR counts
        std::string s(reinterpret_cast<const char*>(b_ + pos_), used);
        pos_ += len;
        return s;
    }
    /// A u32 count of elements of `elem` bytes each, checked against what is left.
    std::uint32_t count(std::size_t elem, const char* what)
    {
        const std::uint32_t c = get<std::uint32_t>(what);
        if (elem && c > (n_ - std::min(n_, pos_)) / elem)
            fail(std::string(what) + " announces " + std::to_string(c) + " elements, more than the message holds");
        return c;
    }
    const std::uint8_t* bytes(std::size_t k, const char* what)
    {
        need(k, what);
        const std::uint8_t* p = b_ + pos_;
        pos_ += k;
        return p;
    }
    RosHeader header()
    {
        RosHeader h;
        if (!cdr_)
            get<std::uint32_t>("the header's sequence number");
        const std::int64_t sec = cdr_ ? std::int64_t(get<std::int32_t>("the header stamp"))
                                      : std::int64_t(get<std::uint32_t>("the header stamp"));
        const std::uint32_t nsec = get<std::uint32_t>("the header stamp");
        h.stampNs = sec * 1000000000LL + std::int64_t(nsec);
        h.frameId = str("the header's frame_id");
        return h;
    }

private:
    const std::uint8_t* b_;
    std::size_t n_, pos_ = 0, origin_ = 0;
    bool cdr_, swap_ = false;
    const std::string& ctx_;
};

class Writer {
public:
    explicit Writer(RosEncoding enc) : cdr_(enc == RosEncoding::Cdr)
    {
        if (cdr_)
            out_ = {0, 1, 0, 0};
    }
    void align(std::size_t a)
    {
        if (cdr_)
            while ((out_.size() - 4) % a)
                out_.push_back(0);
    }
    template <typename T>
    void put(T v)
    {
        align(sizeof(T));
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        out_.insert(out_.end(), p, p + sizeof(T));
    }
    void str(const std::string& s)
    {
        put(std::uint32_t(s.size() + (cdr_ ? 1 : 0)));
        out_.insert(out_.end(), s.begin(), s.end());
        if (cdr_)
            out_.push_back(0);
    }
    void bytes(const std::uint8_t* p, std::size_t n) { out_.insert(out_.end(), p, p + n); }
    void header(const RosHeader& h)
    {
        if (!cdr_)
            put(std::uint32_t(0));
        const std::int64_t sec = h.stampNs / 1000000000LL;
        if (cdr_)
            put(std::int32_t(sec));
        else
            put(std::uint32_t(sec));
        put(std::uint32_t(h.stampNs % 1000000000LL));
        str(h.frameId);
    }
    std::vector<std::uint8_t> take() { return std::move(out_); }

private:
    bool cdr_;
    std::vector<std::uint8_t> out_;
};

} // namespace

RosImage decodeRosImage(const std::uint8_t* bytes, std::size_t size, RosEncoding enc, const std::string& context)
{
    Reader r(bytes, size, enc, context);
    RosImage m;
    m.header = r.header();
    m.height = r.get<std::uint32_t>("the image height");
    m.width = r.get<std::uint32_t>("the image width");
    m.encoding = r.str("the image encoding");
    m.bigEndian = r.get<std::uint8_t>("is_bigendian") != 0;
    m.step = r.get<std::uint32_t>("the image step");
    m.dataBytes = r.count(1, "the image data");
    m.data = r.bytes(m.dataBytes, "the image data");
    return m;
}

RosCameraInfo decodeRosCameraInfo(const std::uint8_t* bytes, std::size_t size, RosEncoding enc,
                                  const std::string& context)
{
    Reader r(bytes, size, enc, context);
    RosCameraInfo m;
    m.header = r.header();
    m.height = r.get<std::uint32_t>("the camera info height");
    m.width = r.get<std::uint32_t>("the camera info width");
    m.distortionModel = r.str("the distortion model");
    m.D.resize(r.count(8, "the distortion coefficients"));
    for (double& d : m.D)
        d = r.get<double>("the distortion coefficients");
    for (double& k : m.K)
        k = r.get<double>("K");
    for (double& k : m.R)
        k = r.get<double>("R");
    for (double& k : m.P)
        k = r.get<double>("P");
    return m; // binning and ROI follow; not needed
}

RosPointCloud2 decodeRosPointCloud2(const std::uint8_t* bytes, std::size_t size, RosEncoding enc,
                                    const std::string& context)
{
    Reader r(bytes, size, enc, context);
    RosPointCloud2 m;
    m.header = r.header();
    m.height = r.get<std::uint32_t>("the cloud height");
    m.width = r.get<std::uint32_t>("the cloud width");
    m.fields.resize(r.count(10, "the point fields"));
    for (RosPointField& f : m.fields) {
        f.name = r.str("a point field name");
        f.offset = r.get<std::uint32_t>("a point field offset");
        f.datatype = r.get<std::uint8_t>("a point field type");
        f.count = r.get<std::uint32_t>("a point field count");
    }
    m.bigEndian = r.get<std::uint8_t>("is_bigendian") != 0;
    m.pointStep = r.get<std::uint32_t>("the point step");
    m.rowStep = r.get<std::uint32_t>("the row step");
    m.dataBytes = r.count(1, "the cloud data");
    m.data = r.bytes(m.dataBytes, "the cloud data");
    m.isDense = r.get<std::uint8_t>("is_dense") != 0;
    return m;
}

std::vector<std::uint8_t> encodeRosImage(const RosImage& m, RosEncoding enc)
{
    Writer w(enc);
    w.header(m.header);
    w.put(m.height);
    w.put(m.width);
    w.str(m.encoding);
    w.put(std::uint8_t(m.bigEndian));
    w.put(m.step);
    w.put(std::uint32_t(m.dataBytes));
    w.bytes(m.data, m.dataBytes);
    return w.take();
}

std::vector<std::uint8_t> encodeRosCameraInfo(const RosCameraInfo& m, RosEncoding enc)
{
    Writer w(enc);
    w.header(m.header);
    w.put(m.height);
    w.put(m.width);
    w.str(m.distortionModel);
    w.put(std::uint32_t(m.D.size()));
    for (double d : m.D)
        w.put(d);
    for (double k : m.K)
        w.put(k);
    for (double k : m.R)
        w.put(k);
    for (double k : m.P)
        w.put(k);
    for (int i = 0; i < 6; ++i) // binning x, y; ROI x, y, height, width
        w.put(std::uint32_t(0));
    w.put(std::uint8_t(0)); // ROI do_rectify
    return w.take();
}

std::vector<std::uint8_t> encodeRosPointCloud2(const RosPointCloud2& m, RosEncoding enc)
{
    Writer w(enc);
    w.header(m.header);
    w.put(m.height);
    w.put(m.width);
    w.put(std::uint32_t(m.fields.size()));
    for (const RosPointField& f : m.fields) {
        w.str(f.name);
        w.put(f.offset);
        w.put(f.datatype);
        w.put(f.count);
    }
    w.put(std::uint8_t(m.bigEndian));
    w.put(m.pointStep);
    w.put(m.rowStep);
    w.put(std::uint32_t(m.dataBytes));
    w.bytes(m.data, m.dataBytes);
    w.put(std::uint8_t(m.isDense));
    return w.take();
}

} // namespace tofmpi
