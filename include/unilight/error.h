// unilight reports every failure as unilight::Error: a kind that callers can branch on and a
// message that names what was wrong and with which input. The library never exits the process.
#pragma once

#include <stdexcept>
#include <string>

namespace unilight {

enum class ErrorKind {
  InvalidArgument,  // the caller passed a bad value (a NaN position, a 0x0 size, ...)
  InvalidFile,      // a scene or light file is malformed or unsafe
  Unsupported,      // the device lacks a feature or limit the request needs
  OutOfMemory,      // the request does not fit the device's memory or limits
  Io,               // a file could not be read or written
  Vulkan,           // a Vulkan call failed (device lost, ...)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

}  // namespace unilight
