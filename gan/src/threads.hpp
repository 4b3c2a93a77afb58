#pragma once

namespace cganrrt::gan {

// LibTorch parallelises convolutions itself; a multi-threaded OpenBLAS underneath would run
// threads x threads on the cores (measured here: 0.104 s/sample with both, 0.068 with one BLAS
// thread, ngf 16, batch 4, 2 cores). Found at run time, as BLAS is a system alternative.
void single_threaded_blas();

// LibTorch threads for inference: all cores (Debian's LibTorch defaults to one).
void use_all_cores();

}  // namespace cganrrt::gan
