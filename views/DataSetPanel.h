#pragma once
// What is open and what is in it: a chooser of the current data set; its file, format,
// frame and particle counts, box and columns; and its type table, whose display radius
// and colour the user edits here (asked for by particleTypeEdited(): the window makes each
// an undoable step in the Workbench, every view follows).
// Reads the Workbench; never loads frames (the box is the shown frame's). GUI thread only.

#include "model/Workbench.h"

#include <QWidget>

class QComboBox;
class QFormLayout;
class QLabel;
class QScrollArea;
class QTableWidget;

namespace coalesce::views {

class DataSetPanel : public QWidget {
    Q_OBJECT

public:
    explicit DataSetPanel(model::Workbench& workbench, QWidget* parent = nullptr);

    // The table's columns, for tests and for whoever styles the panel.
    enum TypeColumn { NameColumn, RadiusColumn, ColourColumn, MassColumn, TypeColumnCount };

Q_SIGNALS:
    // The user edited type `typeIndex` of data set `dataSet` to `type` (one signal per
    // spin-box step); nothing changes until someone applies it.
    void particleTypeEdited(coalesce::model::DataSetId dataSet, std::size_t typeIndex,
                            const coalesce::model::ParticleType& type);

private:
    QLabel* addField(QFormLayout* form, const QString& label, const QString& objectName);
    void syncDataSetList();
    void syncSummary();
    void syncFrameFields();
    // Rebuilds the table when the types differ in number or names, else updates the
    // values in place (an editor the user is typing in must not be destroyed).
    void syncTypes();
    // Lets the table take the height of its rows (up to a limit) rather than the dock's.
    void fitTypesTableHeight();
    void chooseColour(int typeIndex);
    void editRadius(int typeIndex, double radius);
    // The current data set's types become (or stop being) the user's defaults per name.
    void rememberTypesAsDefaults();
    void restoreBuiltInTypeDefaults();

    model::Workbench& workbench_;
    QComboBox* dataSets_;
    QScrollArea* scroll_;
    QWidget* details_; // in scroll_
    QLabel* emptyHint_;
    QLabel* file_;
    QLabel* format_;
    QLabel* lengthUnit_;
    QLabel* frames_;
    QLabel* particles_;
    QLabel* step_;
    QLabel* box_;
    QLabel* origin_;
    QLabel* periodic_;
    QLabel* quantities_;
    QTableWidget* types_;
    QWidget* typeDefaultButtons_;
};

} // namespace coalesce::views
