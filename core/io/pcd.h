#pragma once
/// @file pcd.h
/// PCD point clouds (PCL's format, v0.7): ascii, binary and binary_compressed data; x y z
/// fields of float32 or float64 (other fields are skipped).

#include "geometry/cloud.h"

#include <cstdint>
#include <string>

namespace tofmpi {

struct PcdHeader {
    int width = 0, height = 0;
    std::uint64_t points = 0;
    std::string data; ///< ascii | binary | binary_compressed
    std::uint64_t dataOffset = 0;
    std::size_t recordBytes = 0;
    struct Field {
        std::string name;
        int size = 4;
        char type = 'F';
        int count = 1;
        std::size_t offset = 0; ///< within a binary record
    };
    std::vector<Field> fields;
    int xField = -1, yField = -1, zField = -1;
};

/// Parses the header of `bytes` (the whole file); `file` names it in errors.
PcdHeader parsePcdHeader(const std::uint8_t* bytes, std::uint64_t size, const std::string& file);
/// Reads x y z of every point, in file order; throws Error(InvalidInput) naming the file, the
/// point and the byte offset when the data is truncated or corrupt.
std::vector<Eigen::Vector3f> readPcdPoints(const std::uint8_t* bytes, std::uint64_t size,
                                           const PcdHeader& header, const std::string& file);

/// Writes an organized cloud as binary PCD (x y z float32, NaN for invalid points).
void writePcd(const std::string& file, const PointCloud& cloud);

} // namespace tofmpi
