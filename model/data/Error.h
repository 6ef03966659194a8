#pragma once
// The one exception type of Coalesce: a message plus where it happened (file, line or
// byte offset, field, offending value) and what kind of problem it is. Readers and algorithms
// throw it; the job boundary (CLI, GUI job runner) shows what() to the user unchanged.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace coalesce::model {

struct ErrorContext {
    std::string file;
    std::int64_t line = -1;       // 1-based; -1 when not known
    std::int64_t byteOffset = -1; // from the start of the file; -1 when not known
    std::string field;            // column or header field, e.g. "x" or "BOX BOUNDS"
    std::string value;            // the offending text, shortened

    // Named constructors, so call sites say which kind of place they mean.
    static ErrorContext inFile(std::string file, std::string field = {}, std::string value = {}) {
        return {std::move(file), -1, -1, std::move(field), std::move(value)};
    }
    static ErrorContext atLine(std::string file, std::int64_t line, std::string field = {},
                               std::string value = {}) {
        return {std::move(file), line, -1, std::move(field), std::move(value)};
    }
    static ErrorContext atByte(std::string file, std::int64_t byteOffset, std::string field = {},
                               std::string value = {}) {
        return {std::move(file), -1, byteOffset, std::move(field), std::move(value)};
    }
};

// What went wrong, for code that reacts differently to different problems; the message is
// for people and may change wording, so no caller may inspect it to tell problems apart.
enum class ErrorKind {
    General,      // nothing a caller needs to tell apart from other failures
    Malformed,    // text or bytes that do not follow their syntax
    UnknownKey,   // a key, criterion kind or other name that is not declared
    Duplicate,    // a key given twice where it may appear once
    OutOfRange,   // a well-formed value outside its declared range
    NewerVersion, // a file written by a newer Coalesce than this one
};

class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message, ErrorContext context = {},
                   ErrorKind kind = ErrorKind::General);

    const std::string& message() const noexcept { return message_; }
    const ErrorContext& context() const noexcept { return context_; }
    ErrorKind kind() const noexcept { return kind_; }

private:
    std::string message_;
    ErrorContext context_;
    ErrorKind kind_;
};

// Thrown when a ProgressToken was cancelled; not an error the user needs explained.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

} // namespace coalesce::model
