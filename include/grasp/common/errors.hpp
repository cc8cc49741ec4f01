#pragma once
/// @file
/// The kinds of failure the library reports. Every message names the file or
/// field, says what is wrong and how to fix it. The CLI maps the kinds to exit
/// codes (2 for InputError and FileError, 3 for OutputError).

#include <stdexcept>

namespace grasp {

/// Bad input: an option, a field or the content of a file ("hex_nut.json:
/// contacts[1].mu: must be a number > 0, got -0.2"). Code that predates the kinds
/// throws plain std::invalid_argument for the same purpose; catch that.
struct InputError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// An input file that cannot be read at all: missing, a directory, no permission.
struct FileError : InputError {
  using InputError::InputError;
};

/// An output could not be written.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace grasp
