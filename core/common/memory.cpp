#include "common/memory.h"

#include <malloc.h>

namespace tofmpi {

void keepFreedFrameBuffers()
{
    mallopt(M_MMAP_THRESHOLD, 512 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
}

} // namespace tofmpi
