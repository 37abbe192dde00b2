#include "Recovery.h"

#include "Error.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <unistd.h>

namespace tfddesigner
{

std::string SessionDirectory(const std::string& dir)
{
  QString path = QString::fromStdString(dir);
  if (path.isEmpty())
  {
    path = QString::fromLocal8Bit(qgetenv("TFD_DESIGNER_SESSION_DIR"));
  }
  if (path.isEmpty())
  {
    path = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
      "/tfd-designer/sessions";
  }
  if (!QDir().mkpath(path))
  {
    throw tfd::Error("cannot create the session directory " + path.toStdString());
  }
  return path.toStdString();
}

std::string JournalPathFor(const std::string& directory)
{
  return directory + "/session-" + std::to_string(::getpid()) + ".json";
}

std::string FindAbandonedJournal(const std::string& directory)
{
  const QFileInfoList journals = QDir(QString::fromStdString(directory))
                                   .entryInfoList({ "session-*.json" }, QDir::Files, QDir::Time);
  for (const QFileInfo& journal : journals) // newest first
  {
    bool ok = false;
    const long pid = journal.baseName().mid(8).toLong(&ok);
    if (!ok || pid <= 0 || pid == ::getpid())
    {
      continue;
    }
    // kill(pid, 0) fails with ESRCH when there is no such process: its session was cut short.
    if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
    {
      return journal.absoluteFilePath().toStdString();
    }
  }
  return "";
}

void SetAside(const std::string& journal, const std::string& why)
{
  const QString from = QString::fromStdString(journal);
  QString to = from;
  to.chop(5); // ".json"
  to += "." + QString::fromStdString(why);
  QFile::remove(to);
  QFile::rename(from, to);
}

} // namespace tfddesigner
