#include "ui/main_window.h"

#include <exception>

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QKeySequence>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>

#include "core/io/ply.h"
#include "ui/viewport/cloud_view.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

// A wait cursor for the lifetime of the object, restored on every exit path.
class WaitCursor {
 public:
  WaitCursor() { QGuiApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QGuiApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      viewport_(new VtkViewport(this)),
      cloud_view_(std::make_unique<CloudView>(viewport_)) {
  setWindowTitle(QStringLiteral("colorscan"));
  setCentralWidget(viewport_);
  cloud_status_ = new QLabel(tr("No cloud"), this);
  statusBar()->addPermanentWidget(cloud_status_);
  CreateMenus();
  resize(1024, 768);
}

// cloud_view_ goes first, while the viewport it draws into (a child widget, deleted by
// ~QWidget afterwards) still exists.
MainWindow::~MainWindow() = default;

void MainWindow::CreateMenus() {
  QMenu* file_menu = menuBar()->addMenu(tr("&File"));
  QAction* open = file_menu->addAction(tr("&Open..."), this, &MainWindow::ChooseAndOpenFile);
  open->setShortcut(QKeySequence::Open);
  file_menu->addSeparator();
  QAction* quit = file_menu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::ChooseAndOpenFile() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open point cloud"), QString(),
                                                    tr("PLY files (*.ply);;All files (*)"));
  if (!path.isEmpty()) OpenFile(path);
}

bool MainWindow::OpenFile(const QString& path) {
  try {
    const WaitCursor wait_cursor;
    // The file system's encoding of the name, not necessarily UTF-8.
    const core::PointCloud cloud = core::ReadPly(QFile::encodeName(path).toStdString());
    ShowCloud(cloud, QFileInfo(path).fileName());
    return true;
  } catch (const std::exception& error) {
    // core::InputError (a missing or malformed file) is the expected case; anything else
    // (out of memory on a huge file) must not take the session down either.
    ReportOpenError(path, QString::fromStdString(error.what()));
    return false;
  }
}

void MainWindow::ShowCloud(const core::PointCloud& cloud, const QString& source_name) {
  cloud_view_->Show(cloud);
  const QLocale locale;
  QString text = tr("%1 points").arg(locale.toString(static_cast<qulonglong>(cloud.size())));
  if (cloud.has_faces()) {
    text += tr(", %1 triangles").arg(locale.toString(static_cast<qulonglong>(cloud.faces.size())));
  }
  cloud_status_->setText(text + QStringLiteral(" \u2014 ") + source_name);
  setWindowTitle(source_name + QStringLiteral(" \u2014 colorscan"));
  statusBar()->clearMessage();
}

QString MainWindow::cloud_status_text() const { return cloud_status_->text(); }

void MainWindow::ReportOpenError(const QString& path, const QString& message) {
  const QString name = QFileInfo(path).fileName();
  statusBar()->showMessage(tr("Could not open %1: %2").arg(name, message));
  // open(), not exec(): the window (and a test driving it) keeps running under the box.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Could not open file"),
                              tr("Could not open %1.").arg(name), QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("open_error_box"));
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

}  // namespace colorscan::ui
