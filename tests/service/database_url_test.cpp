// --store URLs: parsed by libpq, a password in them refused without being quoted, described
// for the logs without one.
#include "server/service/database_url.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace luxbound::service {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(DatabaseUrl, OnlyPostgresqlUrlsNameADatabase) {
  EXPECT_TRUE(is_database_url("postgresql://db.example/luxbound"));
  EXPECT_TRUE(is_database_url("postgres://db.example/luxbound"));
  EXPECT_FALSE(is_database_url("sqlite"));
  EXPECT_FALSE(is_database_url("host=db.example dbname=luxbound"));
  EXPECT_EQ(check_database_url("mysql://db.example/luxbound").code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(DatabaseUrl, AUrlWithoutAPasswordIsAccepted) {
  EXPECT_TRUE(check_database_url("postgresql://luxbound@db.example:5433/jobs").ok());
  EXPECT_TRUE(check_database_url("postgresql:///jobs?host=/run/postgresql&user=lux").ok());
  EXPECT_TRUE(
      check_database_url("postgresql://db.example/jobs?passfile=/etc/luxbound/pgpass").ok());
}

TEST(DatabaseUrl, APasswordIsRefusedAndNeverQuoted) {
  for (const char* url : {"postgresql://lux:s3cret-pw@db.example/jobs",
                          "postgresql://db.example/jobs?password=s3cret-pw"}) {
    const absl::Status s = check_database_url(url);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << url;
    EXPECT_THAT(s.message(), HasSubstr("PGPASSWORD"));
    EXPECT_THAT(s.message(), Not(HasSubstr("s3cret-pw")));
  }
}

TEST(DatabaseUrl, AnUnparsableUrlIsRefusedWithoutQuotingIt) {
  const absl::Status s = check_database_url("postgresql://lux:s3cret-pw@[::1/jobs");
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(s.message(), HasSubstr("not a PostgreSQL URL that libpq can parse"));
  EXPECT_THAT(s.message(), Not(HasSubstr("s3cret-pw")));
}

TEST(DatabaseUrl, TheDescriptionNamesDatabaseHostPortAndUser) {
  EXPECT_EQ(describe_database_url("postgresql://lux@db.example:5433/jobs"),
            "postgresql database jobs on db.example:5433 as lux");
  EXPECT_THAT(describe_database_url("postgresql://lux:s3cret-pw@db.example/jobs"),
              Not(HasSubstr("s3cret-pw")));
}

}  // namespace
}  // namespace luxbound::service
