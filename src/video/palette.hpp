#pragma once
// The video's colours in one place, so that the scene, the agents and the legend agree.
// Saturated for the moving agents, muted for the static scene. The agents and the FOV wedge
// as well as the places and regions have the colours of the report (web/src/format.js,
// COLORS), so that the two read alike.

namespace cbfstl::video::internal {

struct Rgb {
  double r, g, b;
};

constexpr Rgb hex(unsigned rgb) {
  return {static_cast<double>((rgb >> 16) & 0xff) / 255.0,
          static_cast<double>((rgb >> 8) & 0xff) / 255.0, static_cast<double>(rgb & 0xff) / 255.0};
}

namespace palette {
inline constexpr Rgb kBackground = hex(0xe3e7ea);  // outside the scene's bounds
inline constexpr Rgb kFloor = hex(0xfbfbf8);
inline constexpr Rgb kGrid = hex(0xe6e9ea);
inline constexpr Rgb kWall = hex(0x37474f);
inline constexpr Rgb kObstacleFill = hex(0xb0bec5);
inline constexpr Rgb kObstacleEdge = hex(0x546e7a);
inline constexpr Rgb kRegion = hex(0x1098ad);
inline constexpr Rgb kPlace = hex(0x2b8a3e);
inline constexpr Rgb kRobot = hex(0xe8590c);
inline constexpr Rgb kRobotEdge = hex(0xa13a05);
inline constexpr Rgb kUser = hex(0x1971c2);
inline constexpr Rgb kUserEdge = hex(0x0b4b8a);
inline constexpr Rgb kPedestrian = hex(0x7048e8);
inline constexpr Rgb kPedestrianEdge = hex(0x4527a0);
inline constexpr Rgb kFovInside = hex(0x2f9e44);
inline constexpr Rgb kFovOutside = hex(0xe03131);
inline constexpr Rgb kPanel = hex(0x263238);
inline constexpr Rgb kPanelRule = hex(0x37474f);
inline constexpr Rgb kText = hex(0xeceff1);
inline constexpr Rgb kTextDim = hex(0x90a4ae);
inline constexpr Rgb kMapText = hex(0x37474f);
inline constexpr Rgb kTaskWaiting = hex(0x78909c);
inline constexpr Rgb kTaskActive = hex(0x42a5f5);
inline constexpr Rgb kTaskDone = hex(0x66bb6a);
inline constexpr Rgb kTaskMissed = hex(0xef5350);
inline constexpr Rgb kStatusRelaxed = hex(0xffa726);
}  // namespace palette

}  // namespace cbfstl::video::internal
