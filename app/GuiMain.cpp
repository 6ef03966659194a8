#include "app/GuiMain.h"

#include "app/CliSupport.h"
#include "app/DisplayProbe.h"
#include "app/MainWindow.h"
#include "model/Workbench.h"
#include "views/ParticleView.h"

#include <QApplication>
#include <QStringList>
#include <QSurfaceFormat>
#include <iostream>

namespace coalesce::app {

int runGui(int argc, char** argv) {
    if (const auto why = whyNoDisplay()) {
        std::cerr << "coalesce: cannot open the application's window: " << *why
                  << "; without a display use `coalesce render` and `coalesce analyze`, or "
                     "run the application in a virtual display: xvfb-run -a coalesce\n";
        return kExitError;
    }
    // The GL context format has to be the default before the application object exists.
    QSurfaceFormat::setDefaultFormat(views::ParticleView::defaultSurfaceFormat());
    QApplication application(argc, argv);
    // The same names as the command line, so both share the cache directory and settings.
    QApplication::setOrganizationName("Coalesce");
    QApplication::setApplicationName("coalesce");
    QApplication::setApplicationDisplayName("Coalesce");
    QApplication::setApplicationVersion(COALESCE_VERSION);
    QApplication::setDesktopFileName("coalesce");

    model::Workbench workbench;
    workbench.setTypeDefaults(std::make_shared<model::TypeDefaults>());
    MainWindow window(workbench);
    window.show();
    window.offerRecovery();
    // arguments() has Qt's own options (-platform, ...) removed and names decoded.
    const QStringList files = QApplication::arguments().mid(1);
    if (!files.isEmpty())
        window.openFiles(files);
    return application.exec();
}

} // namespace coalesce::app
