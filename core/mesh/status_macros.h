// File: status_macros.h
// Early-return helpers for absl::Status. Abseil 20220623 (Debian 12) has no
// status_macros.h of its own, so the two we use are defined here.
#pragma once

#include "absl/status/status.h"
#include "absl/status/statusor.h"

#define BICAMERAL_STATUS_CONCAT_INNER_(a, b) a##b
#define BICAMERAL_STATUS_CONCAT_(a, b) BICAMERAL_STATUS_CONCAT_INNER_(a, b)

// Returns the status from the enclosing function if `expr` is not OK.
#define BICAMERAL_RETURN_IF_ERROR(expr)              \
  do {                                               \
    const ::absl::Status bicameral_status_ = (expr); \
    if (!bicameral_status_.ok()) return bicameral_status_; \
  } while (false)

// `lhs = value of expr`, or returns its status if it is not OK.
#define BICAMERAL_ASSIGN_OR_RETURN(lhs, expr) \
  BICAMERAL_ASSIGN_OR_RETURN_IMPL_(BICAMERAL_STATUS_CONCAT_(bicameral_statusor_, __LINE__), lhs, expr)
#define BICAMERAL_ASSIGN_OR_RETURN_IMPL_(var, lhs, expr) \
  auto var = (expr);                                      \
  if (!var.ok()) return std::move(var).status();          \
  lhs = std::move(var).value()
