#pragma once

#include <string>

namespace cganrrt::core {

// The directory of the file that holds `anchor` (the address of an object in the calling code):
// the shared library when the caller is one, else the executable or Python module it was linked
// into. Empty when the loader cannot tell.
std::string directory_of(const void* anchor);

// A part of cganrrt that lives in a shared object of its own and is opened on first use, so that
// a command which never needs it does not pay for loading it at start-up (LibTorch takes about
// 0.5 s, OpenCV's image codecs 0.1 s). Returns the address of the C symbol `symbol` in
// lib<library>.so, looked for beside the file holding `anchor` (so in the build tree and in an
// installed tree alike), then on the loader's search path. The library stays open until the
// process ends. Throws InputError naming the library, with the loader's reason, when it cannot be
// opened or lacks the symbol; `missing` is appended as the fix.
void* plugin_symbol(const void* anchor, const std::string& library, const char* symbol,
                    const std::string& missing);

}  // namespace cganrrt::core
