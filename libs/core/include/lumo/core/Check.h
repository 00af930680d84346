// LUMO_CHECK: assertions for programming errors. They stay on in Release builds, print the
// condition, the values involved and the place, then abort. User mistakes throw lumo::Error.
#pragma once

#include <sstream>
#include <string>

namespace lumo::detail {
[[noreturn]] void checkFailed(const char* file, int line, const std::string& what);

template <typename A, typename B>
[[noreturn]] void checkOpFailed(const char* file, int line, const char* expr, const A& a,
                                const B& b) {
    std::ostringstream s;
    s << expr << " (" << a << " vs " << b << ")";
    checkFailed(file, line, s.str());
}
}  // namespace lumo::detail

#define LUMO_CHECK(cond) ((cond) ? (void)0 : ::lumo::detail::checkFailed(__FILE__, __LINE__, #cond))

#define LUMO_CHECK_OP_(a, op, b)                                                              \
    do {                                                                                      \
        const auto& lumoCheckA_ = (a);                                                        \
        const auto& lumoCheckB_ = (b);                                                        \
        if (!(lumoCheckA_ op lumoCheckB_))                                                    \
            ::lumo::detail::checkOpFailed(__FILE__, __LINE__, #a " " #op " " #b, lumoCheckA_, \
                                          lumoCheckB_);                                       \
    } while (false)

#define LUMO_CHECK_EQ(a, b) LUMO_CHECK_OP_(a, ==, b)
#define LUMO_CHECK_NE(a, b) LUMO_CHECK_OP_(a, !=, b)
#define LUMO_CHECK_LT(a, b) LUMO_CHECK_OP_(a, <, b)
#define LUMO_CHECK_LE(a, b) LUMO_CHECK_OP_(a, <=, b)
#define LUMO_CHECK_GT(a, b) LUMO_CHECK_OP_(a, >, b)
#define LUMO_CHECK_GE(a, b) LUMO_CHECK_OP_(a, >=, b)
