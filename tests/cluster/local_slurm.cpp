#include "cluster/local_slurm.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QSet>
#include <QStandardPaths>
#include <QThread>

#include <arpa/inet.h>
#include <csignal>
#include <netdb.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <functional>
#include <map>

namespace tofmpi::test {

namespace {
const char* const kDaemons[] = {"munged", "slurmctld", "slurmd"};
const char* const kClients[] = {"sbatch", "squeue", "scontrol", "scancel", "sinfo"};
const char* const kPartition = "tofmpi";

/// A program on the PATH or in the system folders (daemons live in /usr/sbin).
QString program(const QString& name)
{
    QString p = QStandardPaths::findExecutable(name);
    if (p.isEmpty())
        p = QStandardPaths::findExecutable(name, {"/usr/sbin", "/sbin", "/usr/bin", "/bin"});
    return p;
}

bool waitFor(int timeoutMs, const std::function<bool()>& done, const std::function<bool()>& giveUp = {})
{
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < timeoutMs) {
        if (done())
            return true;
        if (giveUp && giveUp())
            return false;
        QThread::msleep(100);
    }
    return done();
}

/// The first IPv4 address of `host`, as Slurm resolves it, or "".
QString resolve(const QString& host)
{
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* list = nullptr;
    if (::getaddrinfo(host.toLocal8Bit().constData(), nullptr, &hints, &list) != 0 || !list)
        return {};
    char text[INET_ADDRSTRLEN] = {};
    ::inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(list->ai_addr)->sin_addr, text, sizeof text);
    ::freeaddrinfo(list);
    return QString::fromLatin1(text);
}

/// A loopback address: 127.0.0.0/8 (Debian's /etc/hosts gives the host's name 127.0.1.1) or ::1.
bool isLocalhost(const QString& address)
{
    return address.startsWith("127.") || address == "::1" || address.startsWith("::ffff:127.");
}

/// A TCP port free on `address` now (bound to port 0, read back, closed).
int freePort(const QString& address)
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
        return 0;
    sockaddr_in a{};
    a.sin_family = AF_INET;
    ::inet_pton(AF_INET, address.toLatin1().constData(), &a.sin_addr);
    socklen_t len = sizeof a;
    int port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) == 0)
        port = ntohs(a.sin_port);
    ::close(fd);
    return port;
}

QString tail(const QString& file, int lines)
{
    QFile f(file);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    QStringList all = QString::fromUtf8(f.readAll()).split('\n', Qt::SkipEmptyParts);
    if (all.size() > lines)
        all = all.mid(all.size() - lines);
    return all.join('\n');
}

/// "0100007F:1F90" (IPv4) or 32 hex digits + ":PORT" (IPv6), as /proc/net/tcp* prints them.
QString procAddress(const QString& field, bool v6)
{
    const QString hex = field.section(':', 0, 0), port = field.section(':', 1, 1);
    unsigned char bytes[16] = {};
    const int words = v6 ? 4 : 1;
    for (int w = 0; w < words; ++w) {
        const quint32 v = hex.mid(w * 8, 8).toUInt(nullptr, 16); // a 32-bit word in host order
        for (int b = 0; b < 4; ++b)
            bytes[w * 4 + b] = static_cast<unsigned char>((v >> (8 * b)) & 0xff);
    }
    char text[INET6_ADDRSTRLEN] = {};
    ::inet_ntop(v6 ? AF_INET6 : AF_INET, bytes, text, sizeof text);
    return QString::fromLatin1(text) + ":" + QString::number(port.toUInt(nullptr, 16));
}
} // namespace

LocalSlurm::LocalSlurm(const QString& root) : root_(QDir(root).absolutePath())
{
    conf_ = root_ + "/slurm.conf";
    mungeSocket_ = root_ + "/munge/munge.socket";
}

LocalSlurm::~LocalSlurm()
{
    stop();
}

QStringList LocalSlurm::missingPrograms()
{
    QStringList missing;
    for (const char* name : kDaemons)
        if (program(name).isEmpty())
            missing << name;
    for (const char* name : kClients)
        if (program(name).isEmpty())
            missing << name;
    return missing;
}

QProcessEnvironment LocalSlurm::environment() const
{
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    for (const QString& key : env.keys())
        for (const char* prefix : {"SLURM", "SQUEUE_", "SBATCH_", "SINFO_", "SCONTROL_", "SCANCEL_", "SRUN_", "SALLOC_"})
            if (key.startsWith(prefix))
                env.remove(key);
    env.insert("SLURM_CONF", conf_);
    return env;
}

ClientRun LocalSlurm::client(const QString& name, const QStringList& args, const QProcessEnvironment& extra,
                             int timeoutMs) const
{
    QProcessEnvironment env = environment();
    env.insert(extra);
    QProcess p;
    p.setProcessEnvironment(env);
    p.setWorkingDirectory(root_);
    const QString path = name.contains('/') ? name : program(name);
    p.start(path.isEmpty() ? name : path, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, name + " did not finish in " + QString::number(timeoutMs) + " ms"};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString LocalSlurm::writeConfig(int cpus)
{
    const passwd* pw = ::getpwuid(::geteuid());
    const QString user = pw && pw->pw_name ? QString::fromLocal8Bit(pw->pw_name) : QString("root");
    const QString address = resolve(host_);
    QStringList c;
    c << "# A one-node cluster for the tofmpi cluster test (generated; nothing outside this folder)"
      << "ClusterName=tofmpi-test"
      << QString("SlurmctldHost=%1(%2)").arg(host_, address) << QString("SlurmctldPort=%1").arg(ctldPort_)
      << QString("SlurmdPort=%1").arg(slurmdPort_)
      // Bind to the address of the host's name (checked to be a loopback address), not to every address.
      << "CommunicationParameters=NoCtldInAddrAny,NoInAddrAny"
      << "SlurmUser=" + user << "SlurmdUser=" + user
      << "AuthType=auth/munge" << "CredType=cred/munge" << "AuthInfo=socket=" + mungeSocket_
      << "StateSaveLocation=" + root_ + "/state" << "SlurmdSpoolDir=" + root_ + "/spool"
      << "SlurmctldPidFile=" + root_ + "/slurmctld.pid" << "SlurmdPidFile=" + root_ + "/slurmd.pid"
      << "SlurmctldLogFile=" + root_ + "/log/slurmctld.log" << "SlurmdLogFile=" + root_ + "/log/slurmd.log"
      << "PlugStackConfig=" + root_ + "/plugstack.conf" << "MailProg=/bin/true"
      // Plug-ins that need no cgroups, no accounting database and no systemd.
      << "ProctrackType=proctrack/linuxproc" << "TaskPlugin=task/none" << "JobAcctGatherType=jobacct_gather/none"
      << "AccountingStorageType=accounting_storage/none" << "JobCompType=jobcomp/none" << "MpiDefault=none"
      << "SelectType=select/cons_tres" << "SelectTypeParameters=CR_CPU" << "SchedulerType=sched/builtin"
      << "ReturnToService=2" << "KillWait=2" << "MinJobAge=600" << "SlurmctldDebug=info" << "SlurmdDebug=info"
      << QString("NodeName=%1 NodeAddr=%2 CPUs=%3 State=UNKNOWN").arg(host_, address).arg(cpus)
      << QString("PartitionName=%1 Nodes=ALL Default=YES MaxTime=INFINITE State=UP").arg(kPartition);
    QFile f(conf_);
    if (!f.open(QIODevice::WriteOnly) || f.write((c.join('\n') + '\n').toUtf8()) < 0)
        return "cannot write " + conf_;
    QFile plugstack(root_ + "/plugstack.conf");
    if (!plugstack.open(QIODevice::WriteOnly))
        return "cannot write " + plugstack.fileName();
    return {};
}

bool LocalSlurm::startDaemon(std::unique_ptr<QProcess>& p, const QString& name, const QStringList& args,
                             const QString& log)
{
    p = std::make_unique<QProcess>();
    p->setProcessEnvironment(environment()); // SLURM_CONF marks it as one of this cluster's
    p->setWorkingDirectory(root_);
    p->setProcessChannelMode(QProcess::MergedChannels);
    p->setStandardOutputFile(log);
    // A daemon ends with the test, even when the test is killed before it can stop it.
    p->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGTERM); });
    p->start(program(name), args);
    return p->waitForStarted(10000);
}

QString LocalSlurm::start(int cpus, int timeoutMs)
{
    if (::geteuid() != 0)
        return "slurmd runs every job as its user, which needs root; this test runs as uid " +
               QString::number(::geteuid()) + " (CI runs it as root)";
    if (!missingPrograms().isEmpty())
        return "not installed: " + missingPrograms().join(", ") + " (apt-get install slurm-wlm munge)";
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0)
        return "this host has no name";
    host_ = QString::fromLocal8Bit(name).section('.', 0, 0);
    const QString address = resolve(host_);
    if (!isLocalhost(address))
        return "this host's name '" + host_ + "' resolves to " + (address.isEmpty() ? QString("nothing") : address) +
               ", not to a loopback address (127.0.0.0/8): slurmctld binds to that address, and nothing of "
               "this test may listen outside the loopback";
    QDir root(root_);
    for (const char* sub : {"munge", "munge-key", "state", "spool", "log"})
        if (!root.mkpath(sub))
            return "cannot create " + root.filePath(sub);
    // munged wants a searchable path to its socket, and a key only its user can read.
    const auto open = QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner | QFile::ReadGroup | QFile::ExeGroup |
                      QFile::ReadOther | QFile::ExeOther;
    QFile::setPermissions(root_, open);
    QFile::setPermissions(root.filePath("munge"), open);
    QFile::setPermissions(root.filePath("munge-key"), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    for (QString d = root_; d.size() > 1; d = QFileInfo(d).path())
        if (!(QFile::permissions(d) & QFile::ExeOther))
            return "munged needs a path to its socket that everyone may search, and " + d + " is not";
    QByteArray key(1024, '\0');
    QRandomGenerator::system()->fillRange(reinterpret_cast<quint32*>(key.data()), key.size() / 4);
    QFile keyFile(root.filePath("munge-key/munge.key"));
    if (!keyFile.open(QIODevice::WriteOnly) || keyFile.write(key) != key.size())
        return "cannot write the munge key";
    keyFile.close();
    keyFile.setPermissions(QFile::ReadOwner);
    ctldPort_ = freePort(address);
    do
        slurmdPort_ = freePort(address);
    while (slurmdPort_ == ctldPort_);
    if (ctldPort_ == 0 || slurmdPort_ == 0)
        return "no free TCP port on " + address;
    if (const QString e = writeConfig(cpus); !e.isEmpty())
        return e;

    auto failed = [&](const QString& what) {
        const QString why = what + "\n" + logTails();
        stop();
        return why;
    };
    const QString keyDir = root.filePath("munge-key");
    if (!startDaemon(munged_, "munged",
                     {"--foreground", "--socket=" + mungeSocket_, "--key-file=" + keyDir + "/munge.key",
                      "--pid-file=" + root.filePath("munge/munged.pid"), "--log-file=" + keyDir + "/munged.log",
                      "--seed-file=" + keyDir + "/munged.seed"},
                     root.filePath("log/munged.out")) ||
        !waitFor(
            10000, [&] { return QFileInfo::exists(mungeSocket_); },
            [&] { return munged_->state() != QProcess::Running; }))
        return failed("munged did not start");
    if (!startDaemon(slurmctld_, "slurmctld", {"-D", "-c", "-f", conf_}, root.filePath("log/slurmctld.out")) ||
        !waitFor(
            timeoutMs / 2, [&] { return client("scontrol", {"ping"}, {}, 10000).out.contains("is UP"); },
            [&] { return slurmctld_->state() != QProcess::Running; }))
        return failed("slurmctld did not start or does not answer");
    QString state;
    if (!startDaemon(slurmd_, "slurmd", {"-D", "-f", conf_}, root.filePath("log/slurmd.out")) ||
        !waitFor(
            timeoutMs / 2,
            [&] {
                state = client("sinfo", {"-h", "-N", "-o", "%T"}, {}, 10000).out.trimmed();
                return state == "idle";
            },
            [&] { return slurmd_->state() != QProcess::Running; }))
        return failed("slurmd did not start or its node is not idle (node state '" + state + "')");
    return {};
}

QStringList LocalSlurm::stop()
{
    if (slurmctld_ && slurmctld_->state() == QProcess::Running) {
        client("scancel", {"--partition", kPartition}, {}, 20000);
        waitFor(15000, [&] {
            const ClientRun r = client("squeue", {"-h", "-o", "%i"}, {}, 10000);
            return r.code != 0 || r.out.trimmed().isEmpty();
        });
    }
    for (std::unique_ptr<QProcess>* p : {&slurmd_, &slurmctld_, &munged_}) {
        if (!*p)
            continue;
        if ((*p)->state() != QProcess::NotRunning) {
            ::kill(pid_t((*p)->processId()), SIGTERM);
            if (!(*p)->waitForFinished(10000)) {
                ::kill(pid_t((*p)->processId()), SIGKILL);
                (*p)->waitForFinished(5000);
            }
        }
        p->reset();
    }
    QStringList killed;
    if (conf_.isEmpty())
        return killed;
    // slurmstepd and job processes end with their jobs; give them a moment, then end them.
    waitFor(5000, [&] { return processes().empty(); });
    for (const auto& [pid, name] : processes()) {
        ::kill(pid_t(pid), SIGKILL);
        killed << QString("%1 (%2)").arg(pid).arg(name);
    }
    return killed;
}

std::map<long, QString> LocalSlurm::processes() const
{
    std::map<long, QString> out;
    const QByteArray marker = "SLURM_CONF=" + conf_.toLocal8Bit();
    const long self = long(::getpid());
    for (const QString& entry : QDir("/proc").entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        bool numeric = false;
        const long pid = entry.toLong(&numeric);
        if (!numeric || pid == self)
            continue;
        QFile env("/proc/" + entry + "/environ");
        if (!env.open(QIODevice::ReadOnly))
            continue;
        if (!env.readAll().split('\0').contains(marker))
            continue;
        QFile comm("/proc/" + entry + "/comm");
        QString name;
        if (comm.open(QIODevice::ReadOnly))
            name = QString::fromLocal8Bit(comm.readAll()).trimmed();
        out[pid] = name;
    }
    return out;
}

QStringList LocalSlurm::listeners(bool outsideLocalhost) const
{
    std::map<QString, std::pair<long, QString>> owners; // socket inode -> process
    for (const auto& [pid, name] : processes()) {
        const QString fdDir = QString("/proc/%1/fd").arg(pid);
        for (const QString& fd : QDir(fdDir).entryList(QDir::AllEntries | QDir::System | QDir::Hidden | QDir::NoDotAndDotDot)) {
            char buf[128] = {}; // "socket:[INODE]"
            const QByteArray path = (fdDir + "/" + fd).toLocal8Bit();
            const ssize_t n = ::readlink(path.constData(), buf, sizeof buf - 1);
            if (n > 0 && std::strncmp(buf, "socket:[", 8) == 0)
                owners[QString::fromLatin1(buf + 8, int(n) - 9)] = {pid, name};
        }
    }
    QStringList out;
    for (const auto& [file, v6] : {std::pair<QString, bool>{"/proc/net/tcp", false}, {"/proc/net/tcp6", true}}) {
        QFile f(file);
        if (!f.open(QIODevice::ReadOnly))
            continue;
        const QStringList lines = QString::fromLatin1(f.readAll()).split('\n', Qt::SkipEmptyParts);
        for (int i = 1; i < lines.size(); ++i) {
            const QStringList cols = lines[i].simplified().split(' ');
            if (cols.size() < 10 || cols[3] != "0A") // 0A: LISTEN
                continue;
            const auto it = owners.find(cols[9]);
            if (it == owners.end())
                continue;
            const QString address = procAddress(cols[1], v6);
            if (outsideLocalhost && isLocalhost(address.section(':', 0, -2)))
                continue;
            out << QString("%1 pid %2 (%3)").arg(address).arg(it->second.first).arg(it->second.second);
        }
    }
    return out;
}

std::map<QString, std::pair<QString, QString>> LocalSlurm::states(const QString& job) const
{
    std::map<QString, std::pair<QString, QString>> out;
    const ClientRun r = client("squeue", {"-h", "-r", "-t", "all", "-j", job, "-o", "%i|%T|%r"}, {}, 15000);
    for (const QString& line : r.out.split('\n', Qt::SkipEmptyParts)) {
        const QStringList f = line.trimmed().split('|');
        if (f.size() == 3)
            out[f[0]] = {f[1], f[2]};
    }
    return out;
}

bool LocalSlurm::waitEnded(const QString& job, int timeoutMs, QString* why) const
{
    static const QSet<QString> active = {"PENDING",      "RUNNING",     "CONFIGURING", "COMPLETING", "REQUEUED",
                                         "REQUEUE_HOLD", "REQUEUE_FED", "RESIZING",    "SUSPENDED",  "SIGNALING",
                                         "STAGE_OUT"};
    QString left;
    bool never = false;
    const bool ended = waitFor(timeoutMs, [&] {
        const auto st = states(job);
        left.clear();
        for (const auto& [id, s] : st) {
            if (!active.contains(s.first))
                continue;
            left += (left.isEmpty() ? "" : ", ") + id + " " + s.first + " (" + s.second + ")";
            never = never || s.second == "DependencyNeverSatisfied";
        }
        return !st.empty() && left.isEmpty();
    }, [&] { return never; });
    if (!ended && why)
        *why = "job " + job + (never ? " waits for a dependency that can never be met: " : " has not ended: ") +
               (left.isEmpty() ? QString("squeue knows no such job") : left);
    return ended;
}

QString LocalSlurm::logTails() const
{
    QString out;
    for (const char* log : {"log/munged.out", "munge-key/munged.log", "log/slurmctld.out", "log/slurmctld.log",
                            "log/slurmd.out", "log/slurmd.log"}) {
        const QString t = tail(root_ + "/" + log, 12);
        if (!t.isEmpty())
            out += QString("--- %1:\n%2\n").arg(log, t);
    }
    return out;
}

} // namespace tofmpi::test
