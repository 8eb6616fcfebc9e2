#pragma once
/// @file process.h
/// Process-wide settings of the programs that run the model, without libtorch's headers (which
/// cost ~30 s of compile time in every file that includes them).

namespace tofmpi {

/// Flushes denormal floats to zero on the calling thread. The CPU computes denormals ~100x
/// slower, and trained weights (weight decay drives unused ones towards zero) hold them: a
/// residual-head model ran 3x slower on 2 threads than on 1, its second thread on denormals.
/// Threads inherit the setting when they are created, so programs call it first thing in
/// main(), before libtorch or Qt start any thread; training and inference call it again.
void flushDenormals();

} // namespace tofmpi
