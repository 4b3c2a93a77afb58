#pragma once

#include <string>

namespace cganrrt::guided {

// How a front end names a plan request's fields in messages.
enum class FieldNaming {
  kKeyPath,      // a request file's key paths, as the library's messages are written
  kCommandLine,  // cganrrt plan's options
  kPython,       // cganrrt.plan's keywords
};

// `message`, one of the library's (which names a field by its key path in a request file, such
// as vehicle.turning_radius), with each field named as the user typed it: --turning-radius on
// the command line, turning_radius in Python. A field a front end does not offer keeps its key
// path (config.step_size comes only from a --config file).
std::string name_fields(const std::string& message, FieldNaming naming);

}  // namespace cganrrt::guided
