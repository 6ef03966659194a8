#include "algorithms/MoleculeGrouping.h"

#include "model/data/Error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

namespace coalesce::algorithms {

namespace {

constexpr auto kIneligible = model::ClusterLabels::kIneligible;

bool isFinite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vectorText(const glm::dvec3& v) {
    return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z);
}

// The molecule type of a set of atom types (bit t set = atom type t present): the one name, or
// the sorted distinct names joined with '+'. Sorted by name so that the same molecule gets
// the same type in every frame, whatever order the reader met the atom types in.
std::string moleculeTypeName(const std::uint64_t* typeSet,
                             const std::vector<std::string>& atomTypeNames) {
    std::vector<std::string> names;
    for (std::size_t t = 0; t < atomTypeNames.size(); ++t)
        if (typeSet[t / 64] & (std::uint64_t{1} << (t % 64)))
            names.push_back(atomTypeNames[t]);
    std::sort(names.begin(), names.end());
    std::string joined = names.front();
    for (std::size_t k = 1; k < names.size(); ++k)
        joined += "+" + names[k];
    return joined;
}

} // namespace

MoleculeFrame groupIntoMolecules(const model::ParticleFrame& atoms,
                                 const model::ParticleTypes& types, const std::string& source) {
    atoms.validate(source);
    MoleculeFrame result;
    model::ParticleFrame& molecules = result.molecules;
    molecules.timestep = atoms.timestep;
    molecules.box = atoms.box;
    const std::size_t atomCount = atoms.size();
    if (atomCount == 0)
        return result;
    if (!atoms.hasMoleculeIds())
        throw model::Error("molecule grouping needs a mol column, but the frame at timestep " +
                               std::to_string(atoms.timestep) + " has none",
                           model::ErrorContext::inFile(source, "mol"));
    const std::vector<double> atomMass = types.massesOf(atoms, source);

    // Sums per molecule, relative to its first atom so that no precision is lost far from
    // the origin and the periodic images of one molecule meet.
    const std::size_t words = (atoms.typeNames.size() + 63) / 64;
    std::vector<std::uint32_t> firstAtom;
    std::vector<glm::dvec3> moment;
    std::vector<glm::dvec3> momentum;
    std::vector<std::uint64_t> typeSets; // `words` words per molecule
    std::unordered_map<std::int64_t, std::uint32_t> indexOfMolecule;
    result.moleculeOfAtom.resize(atomCount);
    for (std::size_t i = 0; i < atomCount; ++i) {
        const glm::dvec3& position = atoms.positions[i];
        if (!isFinite(position))
            throw model::Error("atom " + std::to_string(atoms.ids[i]) +
                                   " has a non-finite position",
                               model::ErrorContext::inFile(source, "x y z", vectorText(position)));
        if (atoms.hasVelocities() && !isFinite(atoms.velocities[i]))
            throw model::Error(
                "atom " + std::to_string(atoms.ids[i]) + " has a non-finite velocity",
                model::ErrorContext::inFile(source, "vx vy vz", vectorText(atoms.velocities[i])));
        const std::int64_t mol = atoms.moleculeIds[i];
        if (mol == 0)
            throw model::Error("atom " + std::to_string(atoms.ids[i]) +
                                   " belongs to no molecule (mol ID 0); molecule grouping needs "
                                   "every atom in a molecule",
                               model::ErrorContext::inFile(source, "mol", "0"));
        const auto [entry, isNew] =
            indexOfMolecule.try_emplace(mol, static_cast<std::uint32_t>(firstAtom.size()));
        const std::uint32_t m = entry->second;
        if (isNew) {
            firstAtom.push_back(static_cast<std::uint32_t>(i));
            molecules.ids.push_back(mol);
            result.masses.push_back(0.0);
            moment.emplace_back(0.0);
            momentum.emplace_back(0.0);
            typeSets.resize(typeSets.size() + words, 0);
        }
        result.moleculeOfAtom[i] = m;
        const std::uint32_t type = atoms.typeIndices[i];
        const double mass = atomMass[type];
        result.masses[m] += mass;
        moment[m] += mass * atoms.box.minimumImage(position - atoms.positions[firstAtom[m]]);
        if (atoms.hasVelocities())
            momentum[m] += mass * atoms.velocities[i];
        typeSets[m * words + type / 64] |= std::uint64_t{1} << (type % 64);
    }

    const std::size_t moleculeCount = firstAtom.size();
    molecules.positions.reserve(moleculeCount);
    molecules.typeIndices.reserve(moleculeCount);
    if (atoms.hasVelocities())
        molecules.velocities.reserve(moleculeCount);
    std::map<std::vector<std::uint64_t>, std::uint32_t> typeOfSet;
    std::map<std::string, std::uint32_t> typeOfName;
    for (std::size_t m = 0; m < moleculeCount; ++m) {
        const double mass = result.masses[m];
        molecules.positions.push_back(
            atoms.box.wrap(atoms.positions[firstAtom[m]] + moment[m] / mass));
        if (atoms.hasVelocities())
            molecules.velocities.push_back(momentum[m] / mass);
        const std::uint64_t* typeSet = typeSets.data() + m * words;
        const std::vector<std::uint64_t> key(typeSet, typeSet + words);
        auto known = typeOfSet.find(key);
        if (known == typeOfSet.end()) {
            const std::string name = moleculeTypeName(typeSet, atoms.typeNames);
            const auto [named, isNewName] =
                typeOfName.try_emplace(name, static_cast<std::uint32_t>(typeOfName.size()));
            if (isNewName)
                molecules.typeNames.push_back(name);
            known = typeOfSet.emplace(key, named->second).first;
        }
        molecules.typeIndices.push_back(known->second);
    }
    return result;
}

model::ClusterLabels expandToAtoms(const model::ClusterLabels& moleculeLabels,
                                   const MoleculeFrame& grouping) {
    const std::size_t moleculeCount = grouping.molecules.size();
    if (moleculeLabels.particleCount() != moleculeCount)
        throw model::Error(
            "cluster labels are for a different set of molecules",
            model::ErrorContext::inFile({}, "molecule count",
                                        std::to_string(moleculeLabels.particleCount()) +
                                            " labels for " + std::to_string(moleculeCount)));
    // The representative of a cluster is its first atom; molecules are ordered by their first
    // atoms, so ClusterLabels numbers the atom clusters exactly as it numbered the molecules'.
    std::vector<std::uint32_t> firstAtomOfCluster(moleculeLabels.clusterCount(), kIneligible);
    std::vector<std::uint32_t> component(grouping.moleculeOfAtom.size());
    for (std::size_t i = 0; i < component.size(); ++i) {
        const std::uint32_t m = grouping.moleculeOfAtom[i];
        if (m >= moleculeCount)
            throw model::Error("atom " + std::to_string(i) + " names molecule " +
                                   std::to_string(m) + ", but there are only " +
                                   std::to_string(moleculeCount) + " molecules",
                               model::ErrorContext::inFile({}, "molecule", std::to_string(m)));
        const std::uint32_t cluster = moleculeLabels.label(m);
        if (cluster == 0) {
            component[i] = kIneligible;
            continue;
        }
        std::uint32_t& first = firstAtomOfCluster[cluster - 1];
        if (first == kIneligible)
            first = static_cast<std::uint32_t>(i);
        component[i] = first;
    }
    return model::ClusterLabels(component, 1);
}

} // namespace coalesce::algorithms
