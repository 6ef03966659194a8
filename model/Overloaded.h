#pragma once
// One visitor from several lambdas, for std::visit over a variant whose alternatives need
// different code (a view setting's bool, int, double or named field).

namespace coalesce::model {

template <typename... F> struct Overloaded : F... { using F::operator()...; };

} // namespace coalesce::model
