#pragma once
// Level of detail while the view moves: software OpenGL (Mesa llvmpipe on laptops, remote
// desktops, login nodes) draws 10^6 spheres at about one frame per second, so frames drawn
// during interaction aim at a time budget instead. A load factor L in (0, 1] is fitted from
// the times of the frames drawn with it; it maps to a pixel scale s (render at 1/s of the
// resolution, then stretch) and a fraction f of the spheres (an even subsample with radii
// grown to keep the density) with f / s² = L. Pure logic, no GL.

namespace coalesce::views::render {

class DetailController {
public:
    struct Detail {
        double pixelScale = 1.0;     // ≥ 1
        double sphereFraction = 1.0; // in (0, 1]
        bool operator==(const Detail&) const = default;
    };
    static constexpr double kDefaultBudgetMilliseconds = 50.0;
    static constexpr double kMinLoad = 1.0 / 4096.0;
    static constexpr double kMaxPixelScale = 3.0;
    // Frames aim at this share of the budget: their times scatter by about ±10 % (llvmpipe
    // on 2 cores), and the budget is what they should keep, not their mean.
    static constexpr double kAimedShareOfBudget = 0.9;

    explicit DetailController(double budgetMilliseconds = kDefaultBudgetMilliseconds);
    // Non-positive or non-finite budgets mean no level of detail: full quality always.
    void setBudget(double milliseconds);
    double budget() const { return budget_; }
    bool enabled() const { return budget_ > 0.0; }

    // For the next frame drawn while moving.
    Detail detail() const { return forLoad(load_); }
    double load() const { return load_; }
    // The time a frame drawn at detail() took; fits the load for the next one.
    void frameTook(double milliseconds);

    // Pixels and spheres share the reduction, each √L (s = L^(−1/4), f = L s²), until s
    // reaches kMaxPixelScale; then the spheres take the rest.
    static Detail forLoad(double load);

private:
    double budget_;
    double load_ = 1.0;
};

} // namespace coalesce::views::render
