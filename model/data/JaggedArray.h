#pragma once
// Rows of different lengths in one contiguous buffer: the compact form of the run results that
// have millions of tiny lists (the sizes of each track, the tracks of each event, the members
// of each flow group). One heap block per array instead of one per row saves memory, page
// faults and allocator time. Append-only; immutable once published, then thread-safe to read.

#include "model/data/HugePages.h"

#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

namespace coalesce::model {

template <typename T> class JaggedArray {
public:
    JaggedArray() = default;
    JaggedArray(std::initializer_list<std::initializer_list<T>> rows) {
        for (const auto& row : rows)
            pushBack(std::span<const T>(row.begin(), row.size()));
    }

    std::size_t size() const { return offsets_.size() - 1; }
    bool empty() const { return size() == 0; }
    std::span<const T> operator[](std::size_t row) const {
        return {values_.data() + offsets_[row], offsets_[row + 1] - offsets_[row]};
    }
    // A row's values, for builders that count into rows laid out in advance.
    std::span<T> mutableRow(std::size_t row) {
        return {values_.data() + offsets_[row], offsets_[row + 1] - offsets_[row]};
    }
    // All values, row after row.
    std::span<const T> values() const { return values_; }

    void pushBack(std::span<const T> row) {
        values_.insert(values_.end(), row.begin(), row.end());
        offsets_.push_back(values_.size());
    }
    // A row of `length` copies of `value`.
    void pushBack(std::size_t length, const T& value) {
        values_.insert(values_.end(), length, value);
        offsets_.push_back(values_.size());
    }
    // Builds a row one value at a time: startRow(), then appendToLastRow() for each value.
    void startRow() { offsets_.push_back(values_.size()); }
    void appendToLastRow(const T& value) {
        values_.push_back(value);
        ++offsets_.back();
    }
    void reserve(std::size_t rows, std::size_t values) {
        offsets_.reserve(rows + 1);
        values_.reserve(values);
    }
    std::size_t memoryBytes() const {
        return offsets_.capacity() * sizeof(std::size_t) + values_.capacity() * sizeof(T);
    }

    bool operator==(const JaggedArray&) const = default;

private:
    HugePageVector<std::size_t> offsets_{0}; // row r is values_[offsets_[r], offsets_[r + 1])
    HugePageVector<T> values_;
};

} // namespace coalesce::model
