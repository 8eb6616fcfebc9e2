#include "common/files.h"

#include "common/error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace tofmpi {

int openForReading(const std::string& path, std::uint64_t& size)
{
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        throwInputError(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        throwInputError(path, std::string("cannot stat: ") + std::strerror(e));
    }
    if (S_ISDIR(st.st_mode)) {
        ::close(fd);
        throwInputError(path, "is a folder, not a file");
    }
    size = std::uint64_t(st.st_size);
    return fd;
}

MappedFile::MappedFile(const std::string& path) : path_(path)
{
    const int fd = openForReading(path, size_);
    if (size_ > 0) {
        void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
        if (p == MAP_FAILED) {
            const int e = errno;
            ::close(fd);
            throwInputError(path, std::string("cannot memory-map: ") + std::strerror(e));
        }
        data_ = static_cast<const std::uint8_t*>(p);
    }
    ::close(fd);
}

MappedFile::~MappedFile() { release(); }

MappedFile::MappedFile(MappedFile&& o) noexcept
    : path_(std::move(o.path_)), data_(o.data_), size_(o.size_)
{
    o.data_ = nullptr;
    o.size_ = 0;
}

MappedFile& MappedFile::operator=(MappedFile&& o) noexcept
{
    if (this != &o) {
        release();
        path_ = std::move(o.path_);
        data_ = o.data_;
        size_ = o.size_;
        o.data_ = nullptr;
        o.size_ = 0;
    }
    return *this;
}

void MappedFile::release() noexcept
{
    if (data_)
        ::munmap(const_cast<std::uint8_t*>(data_), size_);
    data_ = nullptr;
}

std::uint16_t loadU16(const std::uint8_t* p) { return std::uint16_t(p[0] | (p[1] << 8)); }
std::uint32_t loadU32(const std::uint8_t* p)
{
    return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
           (std::uint32_t(p[3]) << 24);
}
std::int32_t loadI32(const std::uint8_t* p) { return std::int32_t(loadU32(p)); }
float loadF32(const std::uint8_t* p)
{
    const std::uint32_t u = loadU32(p);
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

std::uint64_t loadU64(const std::uint8_t* p) { return std::uint64_t(loadU32(p)) | (std::uint64_t(loadU32(p + 4)) << 32); }
std::int64_t loadI64(const std::uint8_t* p) { return std::int64_t(loadU64(p)); }
double loadF64(const std::uint8_t* p)
{
    const std::uint64_t u = loadU64(p);
    double d;
    std::memcpy(&d, &u, sizeof d);
    return d;
}

QByteArray readWholeFile(const std::string& path, std::int64_t maxBytes)
{
    QFile f(QString::fromStdString(path));
    if (!f.exists())
        throwInputError(path, "no such file");
    if (!f.open(QIODevice::ReadOnly))
        throwInputError(path, "cannot open: " + f.errorString().toStdString());
    if (f.size() > maxBytes)
        throwInputError(path, "file is " + std::to_string(f.size()) + " bytes, more than the " +
                                  std::to_string(maxBytes) + " expected");
    QByteArray bytes = f.readAll();
    if (f.error() != QFileDevice::NoError)
        throwInputError(path, "read failed: " + f.errorString().toStdString());
    return bytes;
}

void writeFileAtomically(const std::string& path, const QByteArray& bytes)
{
    QSaveFile f(QString::fromStdString(path));
    if (!f.open(QIODevice::WriteOnly))
        throwOutputError(path, "cannot write: " + f.errorString().toStdString());
    if (f.write(bytes) != bytes.size()) {
        f.cancelWriting();
        throwOutputError(path, "write failed: " + f.errorString().toStdString());
    }
    if (!f.commit())
        throwOutputError(path, "cannot finish writing: " + f.errorString().toStdString());
}

void finishTemporaryFile(std::FILE*& file, const std::string& tmp, const std::string& path)
{
    if (!file)
        return;
    const bool ok = std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
    std::fclose(file);
    file = nullptr;
    if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        throwOutputError(path, std::string("cannot finish writing: ") + std::strerror(e));
    }
}

void ensureDirectory(const std::string& path)
{
    const QString p = QString::fromStdString(path);
    const QFileInfo fi(p);
    if (fi.exists() && !fi.isDir())
        throwOutputError(path, "exists and is not a folder");
    if (!QDir().mkpath(p))
        throwOutputError(path, "cannot create folder");
}

} // namespace tofmpi
