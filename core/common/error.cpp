#include "common/error.h"

namespace tofmpi {

void throwInputError(const std::string& file, const std::string& problem)
{
    throw Error(ErrorCode::InvalidInput, file + ": " + problem);
}

void throwUsageError(const std::string& problem) { throw Error(ErrorCode::Usage, problem); }

void throwOutputError(const std::string& file, const std::string& problem)
{
    throw Error(ErrorCode::Output, file + ": " + problem);
}

} // namespace tofmpi
