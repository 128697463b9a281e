#pragma once
// Standard base64 (RFC 4648, with padding): images and files embedded in HTML pages.
#include <string>

namespace footlab::support {

std::string base64(const std::string& bytes);

}  // namespace footlab::support
