#include "io/pcd.h"

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <QByteArray>

#include <opencv2/core.hpp>

#include <cmath>
#include <cstring>
#include <sstream>

namespace tofmpi {

namespace {

std::vector<std::string> splitWords(const std::string& line)
{
    std::istringstream is(line);
    std::vector<std::string> out;
    std::string w;
    while (is >> w)
        out.push_back(w);
    return out;
}

int toInt(const std::string& s, const std::string& file, const std::string& key)
{
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (end == s.c_str() || *end || errno || v < 0 || v > (1ll << 31) - 1)
        throwInputError(file, "PCD header " + key + " value '" + s + "' is not a valid count");
    return int(v);
}

/// LZF decompression (the codec of PCD binary_compressed). Returns false on corrupt input.
bool lzfDecompress(const std::uint8_t* in, std::size_t inLen, std::uint8_t* out, std::size_t outLen)
{
    std::size_t ip = 0, op = 0;
    while (ip < inLen) {
        const unsigned ctrl = in[ip++];
        if (ctrl < 32) {
            const std::size_t len = ctrl + 1;
            if (ip + len > inLen || op + len > outLen)
                return false;
            std::memcpy(out + op, in + ip, len);
            ip += len;
            op += len;
        } else {
            std::size_t len = ctrl >> 5;
            if (len == 7) {
                if (ip >= inLen)
                    return false;
                len += in[ip++];
            }
            if (ip >= inLen)
                return false;
            const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
            len += 2;
            if (back > op || op + len > outLen)
                return false;
            for (std::size_t i = 0; i < len; ++i, ++op)
                out[op] = out[op - back];
        }
    }
    return op == outLen;
}

double loadValue(const std::uint8_t* p, const PcdHeader::Field& f)
{
    if (f.size == 8) {
        double d;
        std::memcpy(&d, p, 8);
        return d;
    }
    float v;
    std::memcpy(&v, p, 4);
    return v;
}

} // namespace

PcdHeader parsePcdHeader(const std::uint8_t* bytes, std::uint64_t size, const std::string& file)
{
    PcdHeader h;
    std::uint64_t pos = 0;
    std::vector<std::string> names, sizes, types, counts;
    bool haveData = false;
    while (pos < size && !haveData) {
        std::uint64_t end = pos;
        while (end < size && bytes[end] != '\n')
            ++end;
        if (end - pos > 4096)
            throwInputError(file, "PCD header line at byte " + std::to_string(pos) + " is too long");
        std::string line(reinterpret_cast<const char*>(bytes + pos), end - pos);
        pos = end < size ? end + 1 : end;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#')
            continue;
        auto words = splitWords(line);
        if (words.empty())
            continue;
        const std::string key = words[0];
        words.erase(words.begin());
        if (key == "VERSION") {
        } else if (key == "FIELDS") {
            names = words;
        } else if (key == "SIZE") {
            sizes = words;
        } else if (key == "TYPE") {
            types = words;
        } else if (key == "COUNT") {
            counts = words;
        } else if (key == "WIDTH" && words.size() == 1) {
            h.width = toInt(words[0], file, key);
        } else if (key == "HEIGHT" && words.size() == 1) {
            h.height = toInt(words[0], file, key);
        } else if (key == "POINTS" && words.size() == 1) {
            h.points = std::uint64_t(toInt(words[0], file, key));
        } else if (key == "VIEWPOINT") {
        } else if (key == "DATA" && words.size() == 1) {
            h.data = words[0];
            haveData = true;
        } else {
            throwInputError(file, "unexpected PCD header line '" + line.substr(0, 80) + "'");
        }
    }
    if (!haveData)
        throwInputError(file, "PCD header has no DATA line");
    if (h.data != "ascii" && h.data != "binary" && h.data != "binary_compressed")
        throwInputError(file, "PCD DATA '" + h.data + "' is not ascii, binary or binary_compressed");
    if (names.empty() || sizes.size() != names.size() || types.size() != names.size() ||
        (!counts.empty() && counts.size() != names.size()))
        throwInputError(file, "PCD FIELDS, SIZE, TYPE and COUNT lines do not match");
    if (h.points == 0)
        h.points = std::uint64_t(h.width) * std::max(1, h.height);
    if (h.height == 0)
        h.height = 1;
    if (std::uint64_t(h.width) * h.height != h.points)
        throwInputError(file, "PCD WIDTH x HEIGHT (" + std::to_string(h.width) + "x" +
                                  std::to_string(h.height) + ") differs from POINTS " +
                                  std::to_string(h.points));
    for (std::size_t i = 0; i < names.size(); ++i) {
        PcdHeader::Field f;
        f.name = names[i];
        f.size = toInt(sizes[i], file, "SIZE");
        f.type = types[i].empty() ? '?' : types[i][0];
        f.count = counts.empty() ? 1 : toInt(counts[i], file, "COUNT");
        if (f.size != 1 && f.size != 2 && f.size != 4 && f.size != 8)
            throwInputError(file, "PCD field '" + f.name + "' has size " + sizes[i]);
        if (f.count < 1 || f.count > 4096)
            throwInputError(file, "PCD field '" + f.name + "' has count " + std::to_string(f.count));
        f.offset = h.recordBytes;
        h.recordBytes += std::size_t(f.size) * f.count;
        const int idx = int(h.fields.size());
        if (f.name == "x")
            h.xField = idx;
        else if (f.name == "y")
            h.yField = idx;
        else if (f.name == "z")
            h.zField = idx;
        h.fields.push_back(f);
    }
    for (int idx : {h.xField, h.yField, h.zField}) {
        if (idx < 0)
            throwInputError(file, "PCD has no x, y and z fields");
        const auto& f = h.fields[std::size_t(idx)];
        if (f.type != 'F' || (f.size != 4 && f.size != 8) || f.count != 1)
            throwInputError(file, "PCD field '" + f.name + "' must be a single float");
    }
    h.dataOffset = pos;
    return h;
}

std::vector<Eigen::Vector3f> readPcdPoints(const std::uint8_t* bytes, std::uint64_t size,
                                           const PcdHeader& h, const std::string& file)
{
    const std::uint64_t avail = size - h.dataOffset;
    // Check the claimed size against the bytes present before allocating anything.
    std::size_t valuesPerPoint = 0;
    for (const auto& f : h.fields)
        valuesPerPoint += std::size_t(f.count);
    const std::uint64_t minBytes = h.data == "binary"  ? h.points * h.recordBytes
                                   : h.data == "ascii" ? h.points * valuesPerPoint * 2 - 1
                                                       : 8;
    if (h.points > (1ull << 28) || avail < minBytes)
        throwInputError(file, "PCD header claims " + std::to_string(h.points) + " points, but only " +
                                  std::to_string(avail) + " bytes of data follow at byte offset " +
                                  std::to_string(h.dataOffset) + " (truncated at point " +
                                  std::to_string(h.data == "binary" ? avail / h.recordBytes
                                                 : h.data == "ascii" ? avail / (2 * valuesPerPoint)
                                                                     : 0) +
                                  ")");
    std::vector<Eigen::Vector3f> pts(h.points);
    const auto& fx = h.fields[std::size_t(h.xField)];
    const auto& fy = h.fields[std::size_t(h.yField)];
    const auto& fz = h.fields[std::size_t(h.zField)];
    const std::uint8_t* data = bytes + h.dataOffset;
    if (h.data == "binary") {
        const std::uint64_t need = h.points * h.recordBytes;
        if (avail < need) {
            const std::uint64_t whole = avail / h.recordBytes;
            throwInputError(file, "PCD binary data truncated at point " + std::to_string(whole) +
                                      " (byte offset " +
                                      std::to_string(h.dataOffset + whole * h.recordBytes) +
                                      "): " + std::to_string(need) + " bytes needed, " +
                                      std::to_string(avail) + " present");
        }
        for (std::uint64_t i = 0; i < h.points; ++i) {
            const std::uint8_t* r = data + i * h.recordBytes;
            pts[i] = Eigen::Vector3f(float(loadValue(r + fx.offset, fx)),
                                     float(loadValue(r + fy.offset, fy)),
                                     float(loadValue(r + fz.offset, fz)));
        }
    } else if (h.data == "binary_compressed") {
        if (avail < 8)
            throwInputError(file, "PCD compressed data truncated at byte offset " +
                                      std::to_string(h.dataOffset));
        const std::uint32_t csize = loadU32(data), usize = loadU32(data + 4);
        const std::uint64_t need = h.points * h.recordBytes;
        if (usize != need)
            throwInputError(file, "PCD compressed block claims " + std::to_string(usize) +
                                      " bytes, the header implies " + std::to_string(need));
        // LZF expands at most ~ 264/3 times (a 3-byte back-reference copies 264 bytes).
        if (8ull + csize > avail || usize > 100ull * csize + 64)
            throwInputError(file, "PCD compressed data truncated: " + std::to_string(csize) +
                                      " bytes announced at byte offset " +
                                      std::to_string(h.dataOffset + 8) + ", " +
                                      std::to_string(avail - 8) + " present");
        std::vector<std::uint8_t> raw(usize);
        if (!lzfDecompress(data + 8, csize, raw.data(), raw.size()))
            throwInputError(file, "PCD compressed data is corrupt (LZF) at byte offset " +
                                      std::to_string(h.dataOffset + 8));
        // Decompressed data is field-major: all values of field 0, then field 1, ...
        std::vector<std::size_t> start(h.fields.size());
        std::size_t acc = 0;
        for (std::size_t i = 0; i < h.fields.size(); ++i) {
            start[i] = acc;
            acc += std::size_t(h.fields[i].size) * h.fields[i].count * h.points;
        }
        auto at = [&](int field, std::uint64_t i) {
            const auto& f = h.fields[std::size_t(field)];
            return float(loadValue(raw.data() + start[std::size_t(field)] + i * std::size_t(f.size), f));
        };
        for (std::uint64_t i = 0; i < h.points; ++i)
            pts[i] = Eigen::Vector3f(at(h.xField, i), at(h.yField, i), at(h.zField, i));
    } else {
        const char* p = reinterpret_cast<const char*>(data);
        const char* end = p + avail;
        std::size_t perPoint = 0;
        for (const auto& f : h.fields)
            perPoint += std::size_t(f.count);
        std::vector<int> fieldOfToken;
        for (std::size_t i = 0; i < h.fields.size(); ++i)
            for (int c = 0; c < h.fields[i].count; ++c)
                fieldOfToken.push_back(int(i));
        std::string token;
        for (std::uint64_t i = 0; i < h.points; ++i) {
            float xyz[3] = {0, 0, 0};
            for (std::size_t t = 0; t < perPoint; ++t) {
                while (p < end && std::isspace(static_cast<unsigned char>(*p)))
                    ++p;
                const char* s = p;
                while (p < end && !std::isspace(static_cast<unsigned char>(*p)))
                    ++p;
                if (s == p)
                    throwInputError(file, "PCD ascii data ends at point " + std::to_string(i) +
                                              " (byte offset " +
                                              std::to_string(h.dataOffset + std::uint64_t(s - reinterpret_cast<const char*>(data))) +
                                              ")");
                const int field = fieldOfToken[t];
                if (field != h.xField && field != h.yField && field != h.zField)
                    continue;
                token.assign(s, p);
                char* e = nullptr;
                const double v = std::strtod(token.c_str(), &e);
                if (e == token.c_str() || *e)
                    throwInputError(file, "PCD ascii value '" + token.substr(0, 32) + "' at point " +
                                              std::to_string(i) + " is not a number");
                xyz[field == h.xField ? 0 : field == h.yField ? 1 : 2] = float(v);
            }
            pts[i] = Eigen::Vector3f(xyz[0], xyz[1], xyz[2]);
        }
    }
    return pts;
}

void writePcd(const std::string& file, const PointCloud& cloud)
{
    std::ostringstream hdr;
    hdr << "# .PCD v0.7 - Point Cloud Data file format (written by tofmpi)\n"
        << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        << "WIDTH " << cloud.width << "\nHEIGHT " << cloud.height << "\n"
        << "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << cloud.points.size() << "\nDATA binary\n";
    QByteArray bytes = QByteArray::fromStdString(hdr.str());
    const qsizetype at = bytes.size();
    bytes.resize(at + qsizetype(cloud.points.size() * 12));
    std::memcpy(bytes.data() + at, cloud.points.data(), cloud.points.size() * 12);
    writeFileAtomically(file, bytes);
}

namespace detail {

namespace {

class PcdRecording final : public Recording {
public:
    PcdRecording(const std::string& path, const OpenOptions& options)
        : file_(path), unit_(options.pcdUnitMetres)
    {
        info_.path = path;
        info_.format = Format::Pcd;
        info_.bytes = file_.size();
        if (!(unit_ > 0) || !std::isfinite(unit_))
            throwUsageError("PCD unit must be a positive number of metres");
        header_ = parsePcdHeader(file_.data(), file_.size(), path);
        int w = header_.width, h = header_.height;
        if (options.width > 0 || options.height > 0) {
            if (std::uint64_t(options.width) * std::uint64_t(std::max(0, options.height)) != header_.points)
                throwInputError(path, "--width x --height (" + std::to_string(options.width) + "x" +
                                          std::to_string(options.height) + ") differs from the " +
                                          std::to_string(header_.points) + " points of the PCD");
            w = options.width;
            h = options.height;
        } else if (h <= 1) {
            int gw = 0, gh = 0, matches = 0;
            static const int known[][2] = {{640, 360}, {640, 480}, {512, 512}, {1024, 1024},
                                           {320, 240}, {256, 320}, {640, 512}};
            for (const auto& k : known)
                if (std::uint64_t(k[0]) * k[1] == header_.points) {
                    gw = k[0];
                    gh = k[1];
                    ++matches;
                }
            if (matches == 1) {
                w = gw;
                h = gh;
                info_.warnings.push_back("unorganized PCD: assumed a " + std::to_string(w) + "x" +
                                         std::to_string(h) +
                                         " row-major image from its point count (override with "
                                         "--width/--height)");
            } else {
                // A plain point set (e.g. one extracted plane): one row, no image geometry.
                w = int(header_.points);
                h = 1;
                info_.warnings.push_back("unorganized PCD of " + std::to_string(header_.points) +
                                         " points kept as one row: fine for metrics, give --width "
                                         "and --height for image-based work");
            }
        }
        info_.frames = 1;
        info_.width = w;
        info_.height = h;
        info_.planes = {"points", "depth"};
        info_.formatDetail = "PCD (" + header_.data + ", " + std::to_string(header_.points) +
                             " points" + (header_.height > 1 ? ", organized" : ", unorganized") + ")";
        info_.header["pcd_width"] = std::to_string(header_.width);
        info_.header["pcd_height"] = std::to_string(header_.height);
        info_.header["unit_metres"] = std::to_string(unit_);
        resolveCamera(options, std::nullopt, DepthKind::Z);
        refineCameraFromFrame(readFrameImpl(0), options);
    }

protected:
    Frame readFrameImpl(int) const override
    {
        const auto pts = readPcdPoints(file_.data(), file_.size(), header_, info_.path);
        Frame f;
        const int w = info_.width, h = info_.height;
        f.points.create(h, w, CV_32FC3);
        f.depth.create(h, w, CV_32FC1);
        const float nan = std::numeric_limits<float>::quiet_NaN();
        const float scale = float(unit_);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            Eigen::Vector3f p = pts[i] * scale;
            if (!PointCloud::isValid(p) || !std::isfinite(p.x()) || !std::isfinite(p.y()))
                p = Eigen::Vector3f(nan, nan, nan);
            f.points.at<cv::Vec3f>(int(i)) = cv::Vec3f(p.x(), p.y(), p.z());
            f.depth.at<float>(int(i)) = std::isnan(p.z()) ? 0.0f : p.z() * 1e3f;
        }
        f.meta.sourceFile = info_.path;
        f.camera = info_.camera;
        return f;
    }

private:
    MappedFile file_;
    PcdHeader header_;
    double unit_;
};

} // namespace

bool probePcd(const std::uint8_t* d, std::uint64_t size)
{
    const std::string head(reinterpret_cast<const char*>(d), std::size_t(std::min<std::uint64_t>(size, 512)));
    return head.rfind("# .PCD", 0) == 0 || head.rfind("VERSION", 0) == 0 ||
           (head.find("\nFIELDS ") != std::string::npos && head.find("\nDATA ") != std::string::npos);
}

std::unique_ptr<Recording> openPcd(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<PcdRecording>(path, options);
}

} // namespace detail
} // namespace tofmpi
