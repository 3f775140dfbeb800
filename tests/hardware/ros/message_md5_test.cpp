// The kinova_msgs types generated from hardware/ros/msg must carry the md5 sums of kinova-ros's
// own generated code: a subscriber with another md5 silently drops the connection. The expected
// values are those written in kinova-ros's generated message code (kinova_msgs, with
// JointVelocity's seven joints).
#include <gtest/gtest.h>
#include <kinova_msgs/FingerPosition.h>
#include <kinova_msgs/JointVelocity.h>
#include <kinova_msgs/PoseVelocity.h>
#include <ros/message_traits.h>

#include <string>

namespace {

template <class M>
std::string md5() {
  return ros::message_traits::MD5Sum<M>::value();
}
template <class M>
std::string datatype() {
  return ros::message_traits::DataType<M>::value();
}

TEST(KinovaMsgs, PoseVelocityMatchesKinovaRos) {
  EXPECT_EQ(datatype<kinova_msgs::PoseVelocity>(), "kinova_msgs/PoseVelocity");
  EXPECT_EQ(md5<kinova_msgs::PoseVelocity>(), "37cb696ff239fbcc6aa4a04f7318d9da");
}

TEST(KinovaMsgs, JointVelocityMatchesKinovaRos) {
  EXPECT_EQ(datatype<kinova_msgs::JointVelocity>(), "kinova_msgs/JointVelocity");
  EXPECT_EQ(md5<kinova_msgs::JointVelocity>(), "bf16c4e5154848a0767d1aaab0a4796b");
}

TEST(KinovaMsgs, FingerPositionMatchesKinovaRos) {
  EXPECT_EQ(datatype<kinova_msgs::FingerPosition>(), "kinova_msgs/FingerPosition");
  EXPECT_EQ(md5<kinova_msgs::FingerPosition>(), "f56891e5dcd1900989f764a9b845c8e5");
}

TEST(KinovaMsgs, WireSizesAreFloat32Fields) {
  // 6, 7 and 3 float32 fields: 24, 28 and 12 bytes on the wire.
  EXPECT_EQ(ros::serialization::serializationLength(kinova_msgs::PoseVelocity{}), 24U);
  EXPECT_EQ(ros::serialization::serializationLength(kinova_msgs::JointVelocity{}), 28U);
  EXPECT_EQ(ros::serialization::serializationLength(kinova_msgs::FingerPosition{}), 12U);
}

}  // namespace
