#pragma once
// The evolution diagram's state for one cluster run (ARCHITECTURE.md §7, §9), kept by the
// Workbench per run so that sessions save it and undo restores it: which order the lines are
// in, the user's manual moves on top of it, the filter, and what part of the diagram is shown.
// Plain value.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace coalesce::model {

// The part of the diagram on screen: frames along x, diagram units (see DiagramLayout) along y.
struct DiagramViewport {
    double firstFrame = 0.0;
    double lastFrame = 0.0;
    double top = 0.0;
    double bottom = 0.0;
    bool operator==(const DiagramViewport&) const = default;
};

struct DiagramState {
    enum class Order {
        Layout, // crossing-minimising (algorithms::EvolutionLayout)
        Id,     // by track ID (idOrderLayout)
    };

    Order order = Order::Layout;
    // The DiagramFilter's values as canonical "key=value,..." text (formatParameters); empty
    // for the defaults.
    std::string filter;
    // Lines the user dragged: track ID to the centre it was dropped at, in diagram units.
    std::map<std::uint32_t, double> movedTracks;
    // "Selected and connected only": hide tracks that neither are selected nor exchange
    // molecules with a selected track.
    bool selectedAndConnectedOnly = false;
    // nullopt: fit the whole diagram.
    std::optional<DiagramViewport> viewport;

    bool operator==(const DiagramState&) const = default;
};

// "layout" / "id", as sessions and `coalesce diagram --order` write them; nullopt for another
// name.
const char* diagramOrderName(DiagramState::Order order);
std::optional<DiagramState::Order> diagramOrderNamed(const std::string& name);

} // namespace coalesce::model
