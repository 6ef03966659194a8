#include "model/DiagramState.h"

namespace coalesce::model {

const char* diagramOrderName(DiagramState::Order order) {
    return order == DiagramState::Order::Layout ? "layout" : "id";
}

std::optional<DiagramState::Order> diagramOrderNamed(const std::string& name) {
    if (name == "layout")
        return DiagramState::Order::Layout;
    if (name == "id")
        return DiagramState::Order::Id;
    return std::nullopt;
}

} // namespace coalesce::model
