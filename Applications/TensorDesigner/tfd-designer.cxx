// tfd-designer: the TensorDesigner app. `tfd-designer --help` says how it runs; docs/designer.md
// describes the window, the session journal and recovery.
#include "DesignView.h"
#include "MainWindow.h"
#include "SurfaceView.h"
#include "Recovery.h"
#include "Session.h"
#include "StrokesView.h"
#include "SurfaceMode.h"

#include "AtomicFile.h"
#include "Error.h"
#include "FieldIO.h"

#include "tfdIBFVMapper.h"

#include <QApplication>
#include <QFileInfo>
#include <QImage>
#include <QMessageBox>
#include <QSurfaceFormat>
#include <QTimer>

#include <QVTKOpenGLNativeWidget.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

namespace
{
using tfddesigner::Json;

const char* Usage =
  "usage: tfd-designer [DESIGN.json | MESH | IMAGE] [--replay SESSION.json] [--replay-delay MS]\n"
  "                    [--save OUT.json] [--screenshot OUT.png] [--quit]\n"
  "                    [--recover | --no-recover] [--session-dir DIR] [--timing] [--help]\n";

const char* Help =
  "\nTensorDesigner: place design elements and see the tensor field, its degenerate points and\n"
  "separatrices change as you drag them (docs/designer.md). Every change is an action of the\n"
  "session journal, undoable, written to the session directory as it goes, and offered back at\n"
  "the next start if the app did not close.\n\n"
  "  DESIGN.json          open this design file (otherwise a new design, combined exact)\n"
  "  MESH                 or design on this surface (.off, .ply, .obj, .stl, .vtp, .vtk)\n"
  "  IMAGE                or draw strokes on this image (PNG, JPEG, ...; paper 2's design)\n"
  "  --replay SESSION     perform the actions of a session journal, then go on\n"
  "  --replay-delay MS    wait MS milliseconds before each replayed action\n"
  "  --save OUT.json      after the replay, save the design (atomically); on an image, the\n"
  "                       strokes file, or the combined field when OUT ends in .vti\n"
  "  --screenshot OUT.png after the replay, when the field is drawn, write the view's picture\n"
  "  --quit               then exit: 0, or 1 with the message when an action failed\n"
  "  --recover            recover the last session that did not close, without asking\n"
  "  --no-recover         do not offer it (it is kept aside, not deleted)\n"
  "  --session-dir DIR    where journals are written (default $TFD_DESIGNER_SESSION_DIR, else\n"
  "                       the user's data directory, tfd-designer/sessions)\n"
  "  --timing             print how long the first picture took to stderr\n\n"
  "Exit status: 0 on success, 1 when an action, a save or the screenshot failed, 2 for a usage\n"
  "error.\n";

struct Options
{
  std::string design, replay, save, screenshot, sessionDir;
  int replayDelay = -1;
  bool quit = false, recover = false, noRecover = false, timing = false;
};

// Returns 0 to go on, else the exit status (help: 0 is reported as -1).
int Parse(int argc, char** argv, Options& o)
{
  auto usage = [](const std::string& why) {
    std::cerr << "tfd-designer: " << why << "\n" << Usage;
    return 2;
  };
  for (int k = 1; k < argc; ++k)
  {
    const std::string a = argv[k];
    auto value = [&](std::string& to) {
      if (k + 1 >= argc)
      {
        return false;
      }
      to = argv[++k];
      return true;
    };
    if (a == "--help" || a == "-h")
    {
      std::cout << Usage << Help;
      return -1;
    }
    else if (a == "--replay" || a == "--save" || a == "--screenshot" || a == "--session-dir" ||
      a == "--replay-delay")
    {
      std::string v;
      if (!value(v))
      {
        return usage(a + " needs a value");
      }
      if (a == "--replay-delay")
      {
        char* end = nullptr;
        const long ms = std::strtol(v.c_str(), &end, 10);
        if (!*v.c_str() || *end || ms < 0 || ms > 60000)
        {
          return usage("--replay-delay expects milliseconds from 0 to 60000, got '" + v + "'");
        }
        o.replayDelay = static_cast<int>(ms);
      }
      else
      {
        (a == "--replay"          ? o.replay
            : a == "--save"       ? o.save
            : a == "--screenshot" ? o.screenshot
                                  : o.sessionDir) = v;
      }
    }
    else if (a == "--quit")
    {
      o.quit = true;
    }
    else if (a == "--recover")
    {
      o.recover = true;
    }
    else if (a == "--no-recover")
    {
      o.noRecover = true;
    }
    else if (a == "--timing")
    {
      o.timing = true;
    }
    else if (!a.empty() && a[0] == '-')
    {
      return usage("unknown option '" + a + "'");
    }
    else if (o.design.empty())
    {
      o.design = a;
    }
    else
    {
      return usage("one design at a time ('" + o.design + "' and '" + a + "')");
    }
  }
  if (o.recover && o.noRecover)
  {
    return usage("--recover and --no-recover exclude each other");
  }
  if (o.replayDelay >= 0 && o.replay.empty())
  {
    return usage("--replay-delay goes with --replay");
  }
  return 0;
}

// The design or image argument as an action; throws tfd::Error for what it cannot open.
Json OpenAction(const std::string& path)
{
  if (tfddesigner::IsImagePath(path))
  {
    return Json{ { "action", "open" }, { "image", path } };
  }
  if (QFileInfo(QString::fromStdString(path)).suffix().toLower() == "json")
  {
    return Json{ { "action", "open" }, { "design", path } };
  }
  if (tfddesigner::IsMeshFile(path))
  {
    return Json{ { "action", "open" }, { "mesh", path } };
  }
  throw tfd::Error(path +
    ": not a design file (.json), a mesh (.off, .ply, .obj, .stl, .vtp, .vtk) or an image (PNG, "
    "JPEG, TIFF, BMP, PGM, PPM)");
}

// Writes the view's picture as a PNG, atomically.
void WriteScreenshot(QVTKOpenGLNativeWidget* view, const std::string& path)
{
  const QImage picture = view->grabFramebuffer();
  if (picture.isNull())
  {
    throw tfd::Error("cannot grab the view's picture for " + path);
  }
  const std::string temporary = tfd::TemporaryPathFor(path);
  if (!picture.save(QString::fromStdString(temporary), "PNG"))
  {
    tfd::DiscardTemporaryFile(temporary);
    throw tfd::Error("cannot write " + path);
  }
  tfd::CommitTemporaryFile(temporary, path);
}
} // namespace

// Qt's messages go to stderr as usual, except its note that XDG_RUNTIME_DIR is not set, which
// every run under Xvfb without a login session (CI, scripts) would otherwise print.
void QtMessages(QtMsgType type, const QMessageLogContext& context, const QString& message)
{
  if (type == QtWarningMsg && message.startsWith("QStandardPaths: XDG_RUNTIME_DIR not set"))
  {
    return;
  }
  std::cerr << qPrintable(qFormatLogMessage(type, context, message)) << "\n";
  if (type == QtFatalMsg)
  {
    std::abort();
  }
}

int main(int argc, char** argv)
{
  const auto start = std::chrono::steady_clock::now();
  qInstallMessageHandler(QtMessages);
  Options o;
  if (const int rc = Parse(argc, argv, o))
  {
    return rc < 0 ? 0 : rc;
  }
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("tfd-designer");
  tfdcli::QuietVTKOutput();

  auto fail = [](const std::string& why) {
    std::cerr << "tfd-designer: error: " << why << "\n";
    return 1;
  };
  Json opening = Json::array();
  Json replay = Json::array();
  std::string directory, abandoned;
  try
  {
    if (!o.design.empty())
    {
      opening.push_back(OpenAction(o.design));
    }
    if (!o.replay.empty())
    {
      replay = tfddesigner::LoadJournal(o.replay);
    }
    directory = tfddesigner::SessionDirectory(o.sessionDir);
    if (!o.noRecover)
    {
      abandoned = tfddesigner::FindAbandonedJournal(directory);
    }
  }
  catch (const tfd::Error& e)
  {
    return fail(e.what());
  }

  auto window = std::make_unique<tfddesigner::MainWindow>();
  tfddesigner::MainWindow& w = *window;
  tfddesigner::Session& session = *w.GetSession();
  w.SetAskBeforeClosing(!o.quit);
  if (!o.screenshot.empty())
  {
    // One settled, fixed frame: the same picture every run.
    w.GetView()->SetAnimate(false);
    w.GetView()->SetWarmUpFrames(50);
    w.GetSurfaceView()->SetAnimate(false);
    w.GetSurfaceView()->SetWarmUpFrames(50);
    w.GetStrokesView()->SetAnimate(false);
    w.GetStrokesView()->SetWarmUpFrames(50);
  }
  w.show();
  const auto since = [start]() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
  };
  if (o.timing)
  {
    std::cerr << "tfd-designer: window made after " << since() << " ms\n";
    QObject::connect(w.GetWorker(), &tfddesigner::FieldWorker::Finished, &w,
      [since](const tfddesigner::FieldResult& r) {
        std::cerr << "tfd-designer: a field ready after " << since() << " ms (computed in "
                  << 1000 * r.seconds << " ms)\n";
      });
  }

  int status = 0;
  try
  {
    session.SetJournalFile(tfddesigner::JournalPathFor(directory));
    // A scripted run (--quit) recovers only when told to, and leaves the journal for the next
    // interactive start otherwise.
    if (!abandoned.empty() && (o.recover || !o.quit))
    {
      const bool accept = o.recover ||
        QMessageBox::question(&w, "Recover the last session",
          "tfd-designer did not close last time. Recover that session, action by action?") ==
          QMessageBox::Yes;
      if (accept)
      {
        session.Replay(tfddesigner::LoadJournal(abandoned));
        std::cerr << "tfd-designer: recovered " << session.GetJournal().size() << " actions from "
                  << abandoned << "\n";
      }
      tfddesigner::SetAside(abandoned, accept ? "recovered" : "declined");
    }
    else if (o.recover)
    {
      std::cerr << "tfd-designer: no session to recover in " << directory << "\n";
    }
    if (!opening.empty())
    {
      session.Replay(opening);
      w.SetFileName(session.IsStrokesMode() ? QString() : QString::fromStdString(o.design));
      session.GetUndoStack()->setClean();
    }
  }
  catch (const tfd::Error& e)
  {
    status = fail(e.what());
    if (o.quit)
    {
      return status;
    }
  }

  // After the replay: save, screenshot, quit, each once the field of the last action is drawn.
  auto finish = [&]() {
    if (!o.save.empty() && status == 0 && !w.SaveTo(QString::fromStdString(o.save)))
    {
      status = fail("cannot save " + o.save);
    }
    if (!o.screenshot.empty() || o.timing)
    {
      auto* poll = new QTimer(&w);
      poll->setInterval(10);
      QObject::connect(poll, &QTimer::timeout, &w, [&, poll, since]() {
        if (!w.IsUpToDate() || w.GetShownGeneration() == 0)
        {
          return;
        }
        poll->stop();
        if (o.timing)
        {
          std::cerr << "tfd-designer: first picture after " << since() << " ms\n";
        }
        if (!o.screenshot.empty())
        {
          try
          {
            WriteScreenshot(w.GetShownView(), o.screenshot);
          }
          catch (const tfd::Error& e)
          {
            status = fail(e.what());
          }
        }
        if (o.quit)
        {
          w.close();
          QApplication::exit(status);
        }
      });
      poll->start();
    }
    else if (o.quit)
    {
      QTimer::singleShot(0, &w, [&]() {
        w.close();
        QApplication::exit(status);
      });
    }
  };

  if (o.replayDelay >= 0 && !replay.empty())
  {
    // One action at a time, as a user would: the journal grows on disk between them.
    auto* step = new QTimer(&w);
    step->setInterval(o.replayDelay);
    auto next = std::make_shared<std::size_t>(0);
    QObject::connect(step, &QTimer::timeout, &w, [&, step, next]() {
      if (*next >= replay.size())
      {
        step->stop();
        finish();
        return;
      }
      const std::size_t k = (*next)++;
      try
      {
        session.Perform(replay[k]);
      }
      catch (const tfd::Error& e)
      {
        step->stop();
        status = fail(o.replay + ": actions[" + std::to_string(k) + "]: " + e.what());
        finish();
      }
    });
    step->start();
  }
  else
  {
    try
    {
      session.Replay(replay);
    }
    catch (const tfd::Error& e)
    {
      status = fail(o.replay + ": " + e.what());
    }
    finish();
  }

  const int rc = app.exec();
  // A session that closed leaves no journal to recover.
  const std::string journal = session.GetJournalFile();
  session.SetJournalFile("");
  window.reset();
  std::remove(journal.c_str());
  return rc != 0 ? rc : status;
}
