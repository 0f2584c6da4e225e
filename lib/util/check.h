#pragma once
// Programming invariants that stay on in release builds (CHECK) and ones for
// hot loops that vanish there (DCHECK). A failed check is a bug in curvefold,
// not bad input: bad input throws cf::Error (error.h) instead.

#include <sstream>
#include <string>

namespace cf::detail {
[[noreturn]] void check_failed(const char* file, int line, const std::string& what);

template <typename A, typename B>
std::string check_operands(const char* expr, const A& a, const B& b) {
  std::ostringstream s;
  s << expr << " (" << a << " vs " << b << ")";
  return s.str();
}
}  // namespace cf::detail

#define CHECK(cond) ((cond) ? (void)0 : ::cf::detail::check_failed(__FILE__, __LINE__, #cond))

#define CF_CHECK_OP(a, op, b)                                                                    \
  do {                                                                                           \
    const auto& cf_a_ = (a);                                                                     \
    const auto& cf_b_ = (b);                                                                     \
    if (!(cf_a_ op cf_b_))                                                                       \
      ::cf::detail::check_failed(__FILE__, __LINE__,                                             \
                                 ::cf::detail::check_operands(#a " " #op " " #b, cf_a_, cf_b_)); \
  } while (0)

#define CHECK_EQ(a, b) CF_CHECK_OP(a, ==, b)
#define CHECK_NE(a, b) CF_CHECK_OP(a, !=, b)
#define CHECK_LT(a, b) CF_CHECK_OP(a, <, b)
#define CHECK_LE(a, b) CF_CHECK_OP(a, <=, b)
#define CHECK_GT(a, b) CF_CHECK_OP(a, >, b)
#define CHECK_GE(a, b) CF_CHECK_OP(a, >=, b)

#ifdef NDEBUG
#define DCHECK(cond) ((void)0)
#else
#define DCHECK(cond) CHECK(cond)
#endif
