#include "model/data/Error.h"

namespace coalesce::model {
namespace {

std::string shortened(const std::string& text) {
    constexpr std::size_t maxLength = 60;
    std::string out;
    for (char c : text.substr(0, maxLength)) {
        const auto u = static_cast<unsigned char>(c);
        out += (u < 0x20 || u >= 0x7f) ? '?' : c; // binary garbage must not mess up terminals
    }
    if (text.size() > maxLength)
        out += "...";
    return out;
}

std::string describe(const std::string& message, const ErrorContext& c) {
    std::string where = c.file;
    if (c.line >= 0)
        where += (where.empty() ? "line " : ":") + std::to_string(c.line);
    else if (c.byteOffset >= 0)
        where += (where.empty() ? "byte " : ": byte ") + std::to_string(c.byteOffset);
    std::string text = where.empty() ? std::string() : where + ": ";
    if (!c.field.empty())
        text += "field '" + c.field + "': ";
    text += message;
    if (!c.value.empty())
        text += " (value '" + shortened(c.value) + "')";
    return text;
}

} // namespace

Error::Error(const std::string& message, ErrorContext context, ErrorKind kind)
    : std::runtime_error(describe(message, context)), message_(message),
      context_(std::move(context)), kind_(kind) {}

} // namespace coalesce::model
