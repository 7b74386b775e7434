// A real PostgreSQL server for the tests, started by the test process itself: initdb into a
// fresh /tmp directory and the postmaster on a Unix socket in that directory (no TCP port),
// stopped and removed at the end. PostgreSQL refuses to run as root, so as root (CI) the
// binaries run as the `postgres` system user that Debian's package creates, and the directory
// is handed to it. The postmaster is started directly (not daemonised by pg_ctl) with a
// parent-death signal, so it cannot outlive a test process that crashes or is killed.
//
// The binaries: $LUXBOUND_PG_BINDIR, else the newest /usr/lib/postgresql/N/bin.
#pragma once

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <pqxx/pqxx>
#include <string>
#include <thread>
#include <vector>

namespace luxbound::service::testing {

class PostgresTestServer {
 public:
  // Where initdb and postgres are; empty when PostgreSQL is not installed.
  static std::filesystem::path find_bindir() {
    if (const char* dir = std::getenv("LUXBOUND_PG_BINDIR"); dir != nullptr && *dir != 0) {
      return dir;
    }
    std::filesystem::path best;
    int best_version = -1;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator("/usr/lib/postgresql", ec)) {
      const int version = std::atoi(entry.path().filename().c_str());
      if (version > best_version && std::filesystem::exists(entry.path() / "bin" / "postgres")) {
        best_version = version;
        best = entry.path() / "bin";
      }
    }
    return best;
  }

  // Null with `why` set when it cannot start (why says what failed; the log is kept then).
  static std::unique_ptr<PostgresTestServer> start(std::string* why) {
    const std::filesystem::path bindir = find_bindir();
    if (bindir.empty()) {
      *why =
          "PostgreSQL is not installed (no /usr/lib/postgresql/N/bin; apt-get install postgresql)";
      return nullptr;
    }
    std::unique_ptr<PostgresTestServer> server(new PostgresTestServer(bindir));
    if (!server->init(why)) return nullptr;
    return server;
  }

  ~PostgresTestServer() {
    if (postmaster_ > 0) {
      kill(postmaster_, SIGINT);  // fast shutdown: disconnects clients, no checkpoint wait
      int status = 0;
      for (int i = 0; i < 1000 && waitpid(postmaster_, &status, WNOHANG) == 0; ++i) usleep(10000);
      if (waitpid(postmaster_, &status, WNOHANG) == 0) {
        kill(postmaster_, SIGKILL);
        waitpid(postmaster_, &status, 0);
      }
    }
    if (!keep_dir_ && !dir_.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(dir_, ec);
    }
  }
  PostgresTestServer(const PostgresTestServer&) = delete;
  PostgresTestServer& operator=(const PostgresTestServer&) = delete;

  // libpq connection string of `database` on this server.
  std::string url(const std::string& database) const {
    return "host=" + dir_.string() + " port=" + std::to_string(kPort) +
           " user=luxbound dbname=" + database;
  }

  // The same as a postgresql:// URL (what luxbound-server's --store takes).
  std::string uri(const std::string& database) const {
    return "postgresql://luxbound@/" + database + "?host=" + dir_.string() +
           "&port=" + std::to_string(kPort);
  }

  // A new, empty database; returns its name.
  std::string new_database() {
    static std::atomic<int> counter{0};
    const std::string name = "test_" + std::to_string(getpid()) + "_" + std::to_string(counter++);
    pqxx::connection admin(url("postgres"));
    pqxx::nontransaction(admin).exec("CREATE DATABASE " + name);
    return name;
  }
  // A new, empty database; returns its connection string.
  std::string create_database() { return url(new_database()); }

  const std::filesystem::path& dir() const { return dir_; }

 private:
  static constexpr int kPort = 5432;  // only names the socket file in our own directory

  explicit PostgresTestServer(std::filesystem::path bindir) : bindir_(std::move(bindir)) {}

  bool init(std::string* why) {
    char pattern[] = "/tmp/luxbound-pg-XXXXXX";  // short: a socket path has at most 107 bytes
    if (mkdtemp(pattern) == nullptr) {
      *why = "mkdtemp failed";
      return false;
    }
    dir_ = pattern;
    if (geteuid() == 0) {
      const passwd* pw = getpwnam("postgres");
      if (pw == nullptr) {
        *why = "running as root and there is no postgres user to run PostgreSQL as";
        return false;
      }
      uid_ = pw->pw_uid;
      gid_ = pw->pw_gid;
      if (chown(dir_.c_str(), uid_, gid_) != 0) {
        *why = "cannot chown " + dir_.string() + " to postgres";
        return false;
      }
    }
    const std::string data = (dir_ / "data").string(), log = (dir_ / "postgres.log").string();
    const pid_t initdb = spawn({(bindir_ / "initdb").string(), "-D", data, "-U", "luxbound", "-A",
                                "trust", "-E", "UTF8", "--locale=C", "--no-sync"},
                               log, /*die_with_parent=*/false);
    int status = 0;
    if (initdb < 0 || waitpid(initdb, &status, 0) != initdb || !WIFEXITED(status) ||
        WEXITSTATUS(status) != 0) {
      *why = "initdb failed; see " + log;
      keep_dir_ = true;
      return false;
    }
    // No durability needed for tests: fsync off makes a commit cost no disk flush.
    // LUXBOUND_PG_DURABLE=1 keeps PostgreSQL's defaults (for measurements).
    std::vector<std::string> args = {(bindir_ / "postgres").string(),
                                     "-D",
                                     data,
                                     "-k",
                                     dir_.string(),
                                     "-p",
                                     std::to_string(kPort),
                                     "-c",
                                     "listen_addresses=",
                                     "-c",
                                     "max_connections=200"};
    if (std::getenv("LUXBOUND_PG_DURABLE") == nullptr) {
      for (const char* setting : {"fsync=off", "synchronous_commit=off", "full_page_writes=off"}) {
        args.insert(args.end(), {"-c", setting});
      }
    }
    postmaster_ = spawn(args, log, /*die_with_parent=*/true);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline) {
      try {
        pqxx::connection probe(url("postgres"));
        return true;
      } catch (const std::exception&) {
        if (waitpid(postmaster_, &status, WNOHANG) == postmaster_) {
          postmaster_ = -1;
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    }
    *why = "the PostgreSQL server did not accept connections within 30 s; see " + log;
    keep_dir_ = true;
    return false;
  }

  // Runs `argv` as the unprivileged user (as ourselves unless root), output to `log`.
  pid_t spawn(const std::vector<std::string>& argv, const std::string& log, bool die_with_parent) {
    const pid_t pid = fork();
    if (pid != 0) return pid;
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
    }
    if (uid_ != 0 || gid_ != 0) {
      // Like runuser -u postgres, without its extra process between us and postgres.
      if (setgroups(0, nullptr) != 0 || setgid(gid_) != 0 || setuid(uid_) != 0) _exit(126);
    }
    // After the uid change (which clears it): SIGQUIT, immediate shutdown, if we die.
    if (die_with_parent) prctl(PR_SET_PDEATHSIG, SIGQUIT);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }

  std::filesystem::path bindir_, dir_;
  uid_t uid_ = 0;
  gid_t gid_ = 0;
  pid_t postmaster_ = -1;
  bool keep_dir_ = false;
};

// One server per test process, started by the first test that needs it and stopped at exit;
// null (with the reason) if it cannot start.
inline PostgresTestServer* shared_postgres(std::string* why) {
  static std::string reason;
  static std::unique_ptr<PostgresTestServer> server = PostgresTestServer::start(&reason);
  *why = reason;
  return server.get();
}

}  // namespace luxbound::service::testing
