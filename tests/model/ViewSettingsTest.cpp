// The view settings table: every entry is complete and unique where the menu, the session file
// and `coalesce render` need it, the names files and scripts rely on stay as they were, and
// every setting a session keeps comes back from a session file as it was written.
#include "model/ViewSettings.h"

#include "model/Overloaded.h"
#include "model/io/SessionFile.h"

#include <QTemporaryDir>
#include <gtest/gtest.h>
#include <set>
#include <string>

using namespace coalesce;
using model::ViewSettingDescriptor;
using model::ViewSettings;

namespace {

// `settings` with `d`'s value changed to another valid one.
ViewSettings changed(const ViewSettingDescriptor& d, ViewSettings settings) {
    std::visit(
        model::Overloaded{
            [&](bool ViewSettings::*m) { settings.*m = !(settings.*m); },
            [&](int ViewSettings::*m) { settings.*m = static_cast<int>(d.maximum); },
            [&](double ViewSettings::*m) { settings.*m = d.maximum / 4.0; },
            [&](model::AntiAliasing ViewSettings::*m) {
                settings.*m = settings.*m == model::AntiAliasing::None ? model::AntiAliasing::Fxaa
                                                                       : model::AntiAliasing::None;
            },
            [&](glm::vec3 ViewSettings::*m) { settings.*m = glm::vec3(1.0f) - settings.*m; }},
        d.field);
    return settings;
}

std::set<std::string> namesOf(const char* ViewSettingDescriptor::*name) {
    std::set<std::string> names;
    for (const ViewSettingDescriptor& d : model::viewSettingDescriptors())
        if (*(d.*name))
            names.insert(d.*name);
    return names;
}

} // namespace

TEST(ViewSettingsTest, EveryEntryHasALabelATipAndUniqueNames) {
    std::set<std::string> keys, sessionFields, renderOptions;
    for (const ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        EXPECT_TRUE(keys.insert(d.key).second) << d.key;
        EXPECT_STRNE(d.label, "") << d.key;
        EXPECT_STRNE(d.tip, "") << d.key;
        if (*d.sessionField) {
            EXPECT_TRUE(sessionFields.insert(d.sessionField).second) << d.sessionField;
        }
        if (*d.renderOption) {
            EXPECT_TRUE(renderOptions.insert(d.renderOption).second) << d.renderOption;
            EXPECT_TRUE(std::string(d.renderOption).starts_with("--")) << d.renderOption;
        }
        EXPECT_EQ(model::viewSettingDescriptor(d.key), &d);
    }
    EXPECT_EQ(model::viewSettingDescriptor("noSuchSetting"), nullptr);
}

TEST(ViewSettingsTest, NumbersHaveARangeThatHoldsTheirDefault) {
    const ViewSettings defaults;
    for (const ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        const auto expectInRange = [&](double value) {
            EXPECT_LT(d.minimum, d.maximum) << d.key;
            EXPECT_GE(value, d.minimum) << d.key;
            EXPECT_LE(value, d.maximum) << d.key;
            EXPECT_STRNE(d.renderValue, "") << d.key; // the help names the value
        };
        std::visit(model::Overloaded{[&](int ViewSettings::*m) { expectInRange(defaults.*m); },
                                     [&](double ViewSettings::*m) { expectInRange(defaults.*m); },
                                     [](auto) {}},
                   d.field);
    }
}

TEST(ViewSettingsTest, TheNamesFilesAndScriptsUseStayAsTheyWere) {
    EXPECT_EQ(
        namesOf(&ViewSettingDescriptor::renderOption),
        (std::set<std::string>{"--ao", "--ao-resolution", "--ao-strength", "--anti-aliasing",
                               "--cluster-ellipsoids", "--depth-cueing", "--image-space-normals",
                               "--velocity-arrows", "--tendency", "--steady-colour",
                               "--growing-colour", "--decaying-colour", "--flow-arrows"}));
    EXPECT_EQ(
        namesOf(&ViewSettingDescriptor::sessionField),
        (std::set<std::string>{
            "switches.showBox", "switches.colourBoxAxes", "switches.showLegend",
            "switches.showAxes", "switches.clusterEllipsoids", "switches.occlusionCulling",
            "switches.ambientOcclusion", "switches.depthCueing", "switches.imageSpaceNormals",
            "switches.velocityArrows", "switches.statistics", "ambientOcclusion.resolution",
            "ambientOcclusion.strength", "antiAliasing", "switches.tendencyColours",
            "tendency.steady", "tendency.growing", "tendency.decaying", "switches.flowArrows"}));
}

TEST(ViewSettingsTest, EverySettingASessionKeepsComesBackFromTheSessionFile) {
    QTemporaryDir folder;
    ASSERT_TRUE(folder.isValid());
    const std::string path = folder.filePath("settings.coalesce-session").toStdString();
    for (const ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        if (!*d.sessionField)
            continue;
        model::io::SessionDocument session;
        session.view.settings = changed(d, {});
        ASSERT_NE(session.view.settings, ViewSettings{}) << d.key;
        model::io::writeSessionFile(session, path);
        EXPECT_EQ(model::io::readSessionFile(path).view.settings, session.view.settings) << d.key;
    }
}

TEST(ViewSettingsTest, ASessionLeavesTheSettingsItDoesNotKeepAsTheyAre) {
    for (const ViewSettingDescriptor& d : model::viewSettingDescriptors()) {
        const ViewSettings mine = changed(d, {});
        const ViewSettings applied = model::withSessionSettings(mine, ViewSettings{});
        EXPECT_EQ(applied, *d.sessionField ? ViewSettings{} : mine) << d.key;
    }
}

TEST(ViewSettingsTest, ColoursAreWrittenAsHexDigitsAndReadBack) {
    const ViewSettings defaults;
    const ViewSettingDescriptor* steady = model::viewSettingDescriptor("steadyColour");
    ASSERT_NE(steady, nullptr);
    EXPECT_EQ(model::viewSettingText(*steady, defaults), model::hexColour(defaults.steadyColour));
    EXPECT_EQ(model::hexColour({1.0f, 0.5f, 0.0f}), "ff8000");
    EXPECT_EQ(model::colourFromHex("#ff8000"), glm::vec3(1.0f, 128.0f / 255.0f, 0.0f));
    EXPECT_EQ(model::colourFromHex("00FF00"), glm::vec3(0.0f, 1.0f, 0.0f));
    for (const char* bad : {"", "ff80", "ff80000", "gg8000", "#-f8000", "ff 800"})
        EXPECT_EQ(model::colourFromHex(bad), std::nullopt) << bad;
}
