#include "model/data/LengthUnit.h"

#include <array>

namespace coalesce::model {
namespace {

struct UnitNames {
    LengthUnit unit;
    std::string_view symbol;
    std::string_view key;
};

constexpr std::array<UnitNames, 4> kUnits{{
    {LengthUnit::Unknown, "as written", "unknown"},
    {LengthUnit::Angstrom, "Å", "angstrom"},
    {LengthUnit::Nanometre, "nm", "nm"},
    {LengthUnit::Sigma, "σ", "sigma"},
}};

const UnitNames& namesOf(LengthUnit unit) {
    for (const UnitNames& names : kUnits)
        if (names.unit == unit)
            return names;
    return kUnits.front();
}

} // namespace

std::string_view symbolOf(LengthUnit unit) {
    return namesOf(unit).symbol;
}

std::string_view keyOf(LengthUnit unit) {
    return namesOf(unit).key;
}

std::optional<LengthUnit> lengthUnitOfKey(std::string_view key) {
    for (const UnitNames& names : kUnits)
        if (names.key == key)
            return names.unit;
    return std::nullopt;
}

std::optional<double> angstromsPer(LengthUnit unit) {
    switch (unit) {
    case LengthUnit::Angstrom:
        return 1.0;
    case LengthUnit::Nanometre:
        return 10.0;
    case LengthUnit::Sigma:
    case LengthUnit::Unknown:
        break;
    }
    return std::nullopt;
}

} // namespace coalesce::model
