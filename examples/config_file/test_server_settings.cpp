// Example (a): mock a free function in another translation unit that reads a
// configuration file, so the test needs no file. LoadServerSettings() is
// tested exactly as it is; nothing in it was changed to make it testable.
#include <MockItNow/gtest.h>

#include "config.h"
#include "server_settings.h"

TEST(ServerSettings, ReadsEveryKeyFromTheConfigFile) {
  MockItNow::Mocker mocker;
  REGISTER(Config::Read);
  RECORD {
    // The calls LoadServerSettings() must make, in order, and their results.
    EXPECT_RETURN(Config::Read(kServerConfigPath, "port"), std::string("8443"));
    EXPECT_RETURN(Config::Read(kServerConfigPath, "workers"), std::string("500"));
    EXPECT_RETURN(Config::Read(kServerConfigPath, "tls"), std::string("on"));
  }
  REPLAY {
    ServerSettings s = LoadServerSettings();
    EXPECT_EQ(s.port, 8443);
    EXPECT_EQ(s.workers, 64);  // clamped
    EXPECT_TRUE(s.tls);
  }
}  // the Mocker checks here that every recorded call was made

TEST(ServerSettings, MissingKeysKeepTheirDefaults) {
  MockItNow::Mocker mocker;
  // No per-call expectations: every call to Config::Read returns "".
  REGISTER(Config::Read).DefaultReturn(std::string());
  ServerSettings s = LoadServerSettings();
  EXPECT_EQ(s.port, 80);
  EXPECT_EQ(s.workers, 4);
  EXPECT_FALSE(s.tls);
}

TEST(ServerSettings, DirectExpectationsWithArguments) {
  MockItNow::Mocker mocker;
  // The same without RECORD/REPLAY, Google Mock style: match the arguments
  // with With(), MockItNow::Any for any value.
  MOCKITNOW_EXPECT_CALL(Config::Read).With(kServerConfigPath, "port").Return(std::string("8080"));
  MOCKITNOW_EXPECT_CALL(Config::Read).With(MockItNow::Any, MockItNow::Any)
      .Return(std::string())
      .Times(2);
  EXPECT_EQ(LoadServerSettings().port, 8080);
}

TEST(ServerSettings, WithoutAMockTheRealFileIsRead) {
  // No Mocker: the real Config::Read runs and the file does not exist here.
  EXPECT_THROW(LoadServerSettings(), std::runtime_error);
}
