#pragma once
// The user's own defaults per type name ("Ar", "OW", "1"): radius, colour and mass that
// replace the built-in element table whenever a trajectory with that type name is
// opened. Kept in the user's Coalesce settings (QSettings), so they last between
// sessions. GUI-thread object (QSettings is not shared between threads here).
//
// A radius is remembered with its length unit and converted between Å and nm, so an
// oxygen sized in a .gro (nm) fits an XYZ file (Å). It is not applied across σ and a
// physical unit, which have no fixed ratio: there only colour and mass apply. Entries
// from before units were remembered apply as written, as they always did.

#include "model/data/ParticleTypes.h"

#include <QString>
#include <memory>
#include <optional>
#include <string_view>

class QSettings;

namespace coalesce::model {

class TypeDefaults {
public:
    // `settingsFile` empty: the user's Coalesce settings; else an INI file (tests).
    explicit TypeDefaults(const QString& settingsFile = {});
    ~TypeDefaults();
    TypeDefaults(const TypeDefaults&) = delete;
    TypeDefaults& operator=(const TypeDefaults&) = delete;

    // The user's default for `builtIn.name` in `unit`, if one was remembered; it keeps
    // builtIn's radius where the remembered one does not convert into `unit`.
    std::optional<ParticleType> find(const ParticleType& builtIn, LengthUnit unit) const;
    // Remembers `type`, whose radius is in `unit`.
    void remember(const ParticleType& type, LengthUnit unit);
    void forget(std::string_view name);

    // Every type of `types` that has a remembered default gets it, in types' unit.
    void applyTo(ParticleTypes& types) const;

private:
    std::unique_ptr<QSettings> settings_;
};

} // namespace coalesce::model
