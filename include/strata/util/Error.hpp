#pragma once
/// @file Error.hpp
/// @brief The exception types the Strata library throws; the library never prints.

#include <stdexcept>
#include <string>

namespace strata {

/// Root of every error Strata throws; what() is a complete, user-facing sentence.
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// Malformed input text or file content (message carries file and position).
class ParseError : public Error {
  public:
    using Error::Error;
};

/// A file could not be opened, read, written or renamed.
class IoError : public Error {
  public:
    using Error::Error;
};

/// A value outside its legal domain (message quotes the value, its unit and the range).
class ValueError : public Error {
  public:
    using Error::Error;
};

/// A well-formed request that Strata does not support (yet or at all).
class UnsupportedError : public Error {
  public:
    using Error::Error;
};

} // namespace strata
