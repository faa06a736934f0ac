// result.cpp — the names of error codes (see result.hpp).
#include "result.hpp"

namespace tl {

std::string errc_name(Errc c) {
    switch (c) {
        case Errc::Invalid: return "invalid";
        case Errc::Syntax: return "syntax";
        case Errc::Domain: return "domain";
        case Errc::Singular: return "singular";
        case Errc::Degenerate: return "degenerate";
        case Errc::Range: return "range";
        case Errc::Budget: return "budget";
        case Errc::NotFound: return "not_found";
        case Errc::Policy: return "policy";
    }
    return "invalid";
}

}  // namespace tl
