#include "model/TypeDefaults.h"

#include <QSettings>
#include <QUrl>
#include <QVariantList>

namespace coalesce::model {
namespace {

// Type names may hold '/' or other characters QSettings treats as structure.
QString groupOf(std::string_view name) {
    const QByteArray utf8(name.data(), static_cast<qsizetype>(name.size()));
    return QStringLiteral("typeDefaults/") + QString::fromLatin1(QUrl::toPercentEncoding(utf8));
}

} // namespace

TypeDefaults::TypeDefaults(const QString& settingsFile)
    : settings_(settingsFile.isEmpty()
                    ? std::make_unique<QSettings>()
                    : std::make_unique<QSettings>(settingsFile, QSettings::IniFormat)) {}

TypeDefaults::~TypeDefaults() = default;

std::optional<ParticleType> TypeDefaults::find(const ParticleType& builtIn, LengthUnit unit) const {
    settings_->beginGroup(groupOf(builtIn.name));
    const QVariant radius = settings_->value("radius");
    const QVariant rememberedUnit = settings_->value("lengthUnit");
    const QVariantList colour = settings_->value("colour").toList();
    const QVariant mass = settings_->value("mass");
    settings_->endGroup();
    bool radiusOk = false, massOk = false;
    double r = radius.toDouble(&radiusOk);
    const double m = mass.toDouble(&massOk);
    // A hand-edited or damaged entry is ignored rather than giving absurd spheres.
    if (!radiusOk || !massOk || r <= 0.0 || m <= 0.0 || colour.size() != 3)
        return std::nullopt;
    if (rememberedUnit.isValid()) {
        const std::optional<LengthUnit> from =
            lengthUnitOfKey(rememberedUnit.toString().toStdString());
        if (!from)
            return std::nullopt;
        const std::optional<double> fromAngstroms = angstromsPer(*from);
        const std::optional<double> toAngstroms = angstromsPer(unit);
        if (fromAngstroms && toAngstroms)
            r *= *fromAngstroms / *toAngstroms;
        else if (*from != unit)
            r = builtIn.radius;
    }
    ParticleType type{builtIn.name, r, glm::vec3(0.0f), m};
    for (int c = 0; c < 3; ++c) {
        bool ok = false;
        type.colour[c] = static_cast<float>(colour[c].toDouble(&ok));
        if (!ok || type.colour[c] < 0.0f || type.colour[c] > 1.0f)
            return std::nullopt;
    }
    return type;
}

void TypeDefaults::remember(const ParticleType& type, LengthUnit unit) {
    settings_->beginGroup(groupOf(type.name));
    settings_->setValue("radius", type.radius);
    settings_->setValue(
        "lengthUnit",
        QString::fromUtf8(keyOf(unit).data(), static_cast<qsizetype>(keyOf(unit).size())));
    settings_->setValue("colour", QVariantList{type.colour.r, type.colour.g, type.colour.b});
    settings_->setValue("mass", type.mass);
    settings_->endGroup();
    settings_->sync();
}

void TypeDefaults::forget(std::string_view name) {
    settings_->remove(groupOf(name));
    settings_->sync();
}

void TypeDefaults::applyTo(ParticleTypes& types) const {
    for (std::size_t i = 0; i < types.size(); ++i)
        if (auto remembered = find(types[i], types.lengthUnit()))
            types.set(i, std::move(*remembered));
}

} // namespace coalesce::model
