// result.hpp — a value or an Error, for core functions that can fail on user input.
// The core never throws for bad input (the wasm build has exception catching off): it returns Result.
//
// An Error has a code (what kind of failure, for code to branch on), a message (for people, never
// parsed by code) and an optional 1-based column. Code that needs to tell failures apart compares
// codes: nothing anywhere branches on the text of a message (a ctest grep enforces it).
#pragma once
#include <optional>
#include <string>
#include <utility>

namespace tl {

// What kind of failure. Add a code when a caller must react to a failure differently; a failure that is
// only shown to people keeps `Invalid`.
enum class Errc {
    Invalid,          // bad input in general (the message says what)
    Syntax,           // an expression or file that does not parse
    Domain,           // a number outside its domain: division by zero, sqrt(-1), overflow
    Singular,         // a matrix that cannot be inverted
    Degenerate,       // points that do not determine a transform (collinear, coincident)
    Range,            // a value outside the range the function handles (too large, too small)
    Budget,           // work that would exceed a cap (pieces, points, memory): a larger step may fit
    NotFound,         // a name, entry or index that does not exist
    Policy,           // an answer a worksheet step does not allow (not a wrong answer)
};

// The code's name in JSON ("singular", "not_found", …): the "code" field of every failure the core prints.
std::string errc_name(Errc c);

struct Error {
    Errc code = Errc::Invalid;
    std::string message;   // for people: what is wrong and where
    int column = -1;       // 1-based column in the text it is about, -1 when none
};

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : value_(std::move(value)) {}                     // success
    Result(Error e) : error_(std::move(e)) {}                          // failure
    static Result fail(std::string message, int column = -1) {        // failure with code Invalid
        return Result(Error{Errc::Invalid, std::move(message), column});
    }
    static Result fail(Errc code, std::string message, int column = -1) {
        return Result(Error{code, std::move(message), column});
    }
    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }
    const T& value() const { return *value_; }                        // precondition: ok()
    T& value() { return *value_; }
    const T& operator*() const { return *value_; }
    T& operator*() { return *value_; }
    const T* operator->() const { return &*value_; }
    T* operator->() { return &*value_; }
    const Error& err() const { return error_; }                       // code Invalid + empty message when ok()
    Errc code() const { return error_.code; }
    const std::string& error() const { return error_.message; }       // empty when ok()
    int column() const { return error_.column; }                      // -1 when not about a column

private:
    std::optional<T> value_;
    Error error_;
};

// A check that returns nothing on success.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;                                                // success
    Result(Error e) : failed_(true), error_(std::move(e)) {}
    static Result fail(std::string message, int column = -1) { return Result(Error{Errc::Invalid, std::move(message), column}); }
    static Result fail(Errc code, std::string message, int column = -1) { return Result(Error{code, std::move(message), column}); }
    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const Error& err() const { return error_; }
    Errc code() const { return error_.code; }
    const std::string& error() const { return error_.message; }
    int column() const { return error_.column; }

private:
    bool failed_ = false;
    Error error_;
};

}  // namespace tl
