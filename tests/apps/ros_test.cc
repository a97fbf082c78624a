// issue #48, sim-to-sim through ros on 127.0.0.1: a rosmaster, `hipan sim serve` (a go1 in mujoco
// behind a robot's topics, at the start of a Room task the in-process evaluation reaches) and the unchanged robot node `hipan_ros`. The
// test publishes bad input the node must refuse with a reason while the robot stands safe (depth of
// another encoding, a joint state of 11 joints, a goal that is not finite or out of reach), then
// the simulated robot's own goal, and waits for the node's status to say it is reached. Bounded in
// time; the processes are killed at the end whatever happened.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/String.h>
#include <sys/socket.h>
#include <netinet/in.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>

namespace {

std::string bin(const std::string& name) { return std::string(HIPAN_BINARY_DIR) + "/bin/" + name; }

int free_port() {
  const int s = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET, a.sin_addr.s_addr = htonl(INADDR_LOOPBACK), a.sin_port = 0;
  bind(s, reinterpret_cast<sockaddr*>(&a), sizeof(a));
  socklen_t n = sizeof(a);
  getsockname(s, reinterpret_cast<sockaddr*>(&a), &n);
  close(s);
  return ntohs(a.sin_port);
}

// a process in the background, killed (its group) when this goes
struct Background {
  std::string pid_file;
  Background(const std::string& cmd, const std::string& log, const std::string& name) {
    pid_file = "/tmp/hipan_ros_test_" + name + "_" + std::to_string(getpid()) + ".pid";
    const std::string line = "setsid " + cmd + " > " + log + " 2>&1 & echo $! > " + pid_file;
    EXPECT_EQ(std::system(line.c_str()), 0) << line;
  }
  ~Background() {
    std::ifstream in(pid_file);
    long pid = 0;
    if (in >> pid && pid > 0) std::system(("kill -TERM -" + std::to_string(pid) + " 2>/dev/null").c_str());
    std::remove(pid_file.c_str());
  }
};

std::string read_text(const std::string& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(Ros, TheNodeRefusesBadInputThenBringsTheSimulatedGo1ToTheGoal) {
  const int port = free_port();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  setenv("ROS_MASTER_URI", uri.c_str(), 1);
  setenv("ROS_IP", "127.0.0.1", 1);
  const std::string home = ::testing::TempDir() + "hipan_ros_home_" + std::to_string(getpid());
  std::system(("mkdir -p " + home).c_str());
  setenv("ROS_HOME", home.c_str(), 1);
  const std::string logs = home + "/";
  // the task: the first short Room task the in-process evaluation (physics tier) reaches
  const std::string eval = home + "/eval";
  ASSERT_EQ(std::system((bin("hipan") + " eval nav --method hipan --tier physics --family room --tasks-per-band 6 "
                         "--seeds 1 --out " + eval + " > /dev/null 2>&1").c_str()), 0);
  const std::string episodes = read_text(eval + "/episodes.csv");
  std::istringstream rows(episodes);
  std::string row, task;
  std::getline(rows, row);  // method,family,world_seed,run_seed,task_id,band_lo,band_hi,success,...,shortest_path_m (12)
  while (task.empty() && std::getline(rows, row)) {
    std::vector<std::string> f;
    std::stringstream cells(row);
    for (std::string c; std::getline(cells, c, ',');) f.push_back(c);
    if (f.size() > 12 && f[7] == "1" && std::stod(f[12]) <= 8.0) task = f[4];
  }
  ASSERT_FALSE(task.empty()) << "the in-process evaluation reached no short Room task:\n" << episodes;
  Background master("rosmaster --core -p " + std::to_string(port), logs + "master.log", "master");
  std::this_thread::sleep_for(std::chrono::seconds(2));
  // the robot in mujoco at that task's start, its goal published after 12 s
  Background sim("stdbuf -oL " + bin("hipan_sim_serve") + " --family room --task " + task + " --per-band 6 --goal-after 12 --duration 60",
                 logs + "serve.log", "serve");
  Background node("stdbuf -oL " + bin("hipan_ros"), logs + "node.log", "node");
  int argc = 0;
  ros::init(argc, nullptr, "hipan_ros_test", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  ros::NodeHandle nh;
  std::string status;
  auto sub = nh.subscribe<std_msgs::String>("hipan/status", 10, [&](const std_msgs::String::ConstPtr& m) { status = m->data; });
  auto depth = nh.advertise<sensor_msgs::Image>("camera/depth/image_rect_raw", 2);
  auto joints = nh.advertise<sensor_msgs::JointState>("joint_states", 2);
  auto goal = nh.advertise<geometry_msgs::PoseStamped>("move_base_simple/goal", 1);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  auto wait_for = [&](const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (status.find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  };
  ASSERT_TRUE(wait_for("\"safety\":\"run\"", 30)) << "the node never stood the robot up; status " << status << "\n"
                                                    << read_text(logs + "node.log") << read_text(logs + "serve.log");
  // bad input, each refused with its reason; the robot keeps standing
  sensor_msgs::Image rgb;
  rgb.header.stamp = ros::Time::now(), rgb.encoding = "rgb8", rgb.width = 4, rgb.height = 2, rgb.step = 12;
  rgb.data.assign(24, 0);
  depth.publish(rgb);
  EXPECT_TRUE(wait_for("\"last_refusal\":\"depth: depth encoding 'rgb8'", 5)) << status;
  // an all-zero frame (no return anywhere), then one stamped before the last accepted (out of order);
  // the node logs each kind of refusal at most once a second
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  sensor_msgs::Image zeros;
  zeros.header.stamp = ros::Time::now(), zeros.encoding = "16UC1", zeros.width = 320, zeros.height = 180;
  zeros.step = 640, zeros.data.assign(640 * 180, 0);
  depth.publish(zeros);
  EXPECT_TRUE(wait_for("no valid pixel", 5)) << status;
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  sensor_msgs::Image old = zeros;
  old.header.stamp = ros::Time(1.0);
  for (size_t i = 0; i < old.data.size(); i += 2) old.data[i + 1] = 0x07;  // 1.79 m everywhere
  depth.publish(old);
  EXPECT_TRUE(wait_for("out of order", 5)) << status;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  sensor_msgs::JointState eleven;
  eleven.header.stamp = ros::Time::now();
  for (int j = 0; j < 11; ++j) eleven.name.push_back("joint" + std::to_string(j)), eleven.position.push_back(0);
  joints.publish(eleven);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  geometry_msgs::PoseStamped far;
  far.pose.position.x = std::numeric_limits<double>::quiet_NaN(), far.pose.orientation.w = 1;
  goal.publish(far);
  EXPECT_TRUE(wait_for("\"last_refusal\":\"goal", 5)) << status;
  far.pose.position.x = 500;
  goal.publish(far);
  EXPECT_TRUE(wait_for("unreachable", 5)) << status;
  EXPECT_NE(status.find("\"safety\":\"run\""), std::string::npos) << status;
  EXPECT_NE(status.find("\"goal\":\"idle\""), std::string::npos) << status;
  const std::string node_log = read_text(logs + "node.log");
  EXPECT_NE(node_log.find("refused depth: "), std::string::npos) << node_log;
  EXPECT_NE(node_log.find("refused joint state: "), std::string::npos) << node_log;
  // the simulated robot's own goal, one the in-process evaluation reaches: reached through ros
  EXPECT_TRUE(wait_for("\"goal\":\"reached\"", 45)) << status << "\n" << read_text(logs + "serve.log");
  EXPECT_NE(read_text(logs + "serve.log").find("at the goal"), std::string::npos) << read_text(logs + "serve.log");
  std::printf("the node's last status: %s\n", status.c_str());  // its latency figures (docs/PERFORMANCE.md)
  spinner.stop();
  ros::shutdown();
}

}  // namespace
