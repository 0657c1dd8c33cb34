#include "world_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace aloft::plot {
namespace {

void draw_obstacle(Canvas& canvas, const Obstacle& obstacle) {
  cairo_t* cr = canvas.cr();
  canvas.polygon_path(obstacle.polygon);
  if (obstacle.no_fly && obstacle.blocks_sight) {
    canvas.set_colour(kBuilding);
    cairo_fill(cr);
  } else if (obstacle.blocks_sight) {
    canvas.set_colour(kSightBlocker, 0.9);
    cairo_fill(cr);
  } else {
    // A no-fly zone the camera sees into: outline and hatching, its inside left visible.
    cairo_save(cr);
    cairo_clip_preserve(cr);
    canvas.set_colour(kNoFlyZone, 0.18);
    cairo_fill_preserve(cr);
    const Box box = obstacle.polygon.bounds();
    const Vec2 a = canvas.to_picture(box.min), b = canvas.to_picture(box.max);
    const double size = std::abs(b.x() - a.x()) + std::abs(b.y() - a.y());
    canvas.set_colour(kNoFlyZone, 0.6);
    cairo_set_line_width(cr, 1.0);
    for (double d = -size; d < size; d += 6.0) {
      cairo_move_to(cr, a.x() + d, a.y());
      cairo_line_to(cr, a.x() + d + size, a.y() - size);
    }
    cairo_stroke(cr);
    cairo_restore(cr);
    canvas.polygon_path(obstacle.polygon);
    canvas.set_colour(kNoFlyZone);
    cairo_set_line_width(cr, 2.0);
    cairo_stroke(cr);
  }
}

void draw_agent(Canvas& canvas, const AgentSpec& agent) {
  cairo_t* cr = canvas.cr();
  const bool danger = agent.kind == AgentKind::danger;
  const Rgb colour = danger ? kDanger : kTarget;
  const double radius_m = danger ? agent.cost_radius_m : agent.classification_radius_m;
  // The prior's 1 σ, shaded; the cost or classification radius, a ring.
  canvas.circle_path(agent.prior.mean, agent.prior.sigma_m);
  canvas.set_colour(colour, 0.12);
  cairo_fill(cr);
  canvas.circle_path(agent.prior.mean, radius_m);
  canvas.set_colour(colour, 0.8);
  cairo_set_line_width(cr, 1.5);
  if (danger) {
    const double dashes[] = {4.0, 3.0};
    cairo_set_dash(cr, dashes, 2, 0.0);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  const Vec2 p = canvas.to_picture(agent.prior.mean);
  cairo_new_path(cr);
  cairo_arc(cr, p.x(), p.y(), 4.5, 0, 2.0 * std::numbers::pi);
  canvas.set_colour(colour);
  cairo_fill(cr);
  canvas.text(Vec2(p.x() + 7, p.y() - 6), agent.id, 9.0, colour);
}

}  // namespace

void draw_world(Canvas& canvas, const Mission& mission) {
  cairo_t* cr = canvas.cr();
  const Vec2 lo = canvas.to_picture(Vec2(mission.bounds.min.x(), mission.bounds.max.y()));
  const Vec2 hi = canvas.to_picture(Vec2(mission.bounds.max.x(), mission.bounds.min.y()));
  cairo_rectangle(cr, lo.x(), lo.y(), hi.x() - lo.x(), hi.y() - lo.y());
  canvas.set_colour({0.97, 0.97, 0.95});
  cairo_fill_preserve(cr);
  canvas.set_colour({0.2, 0.2, 0.2});
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  canvas.set_colour(kRoad);
  cairo_set_line_width(cr, std::max(2.0, canvas.metres_to_picture(3.0)));
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const RoadLink& link : mission.roads.links()) {
    const Vec2 a = canvas.to_picture(mission.roads.node_position(link.from));
    const Vec2 b = canvas.to_picture(mission.roads.node_position(link.to));
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
  }
  cairo_stroke(cr);

  for (const FinishArea& area : mission.finish_areas) {
    const Vec2 a = canvas.to_picture(Vec2(area.area.min.x(), area.area.max.y()));
    const Vec2 b = canvas.to_picture(Vec2(area.area.max.x(), area.area.min.y()));
    cairo_rectangle(cr, a.x(), a.y(), b.x() - a.x(), b.y() - a.y());
    canvas.set_colour(kFinishArea, 0.55);
    cairo_fill(cr);
    char label[32];
    std::snprintf(label, sizeof label, "R_fa = %g", area.reward);
    canvas.text(Vec2(a.x() + 2, a.y() - 3), label, 9.0, {0.1, 0.4, 0.15});
  }
  draw_obstacles(canvas, mission);
  for (const AgentSpec& agent : mission.agents) draw_agent(canvas, agent);

  canvas.start_marker(canvas.to_picture(mission.vehicle.start), kStart);
}

void draw_obstacles(Canvas& canvas, const Mission& mission) {
  for (const Obstacle& obstacle : mission.obstacles) draw_obstacle(canvas, obstacle);
}

std::vector<LegendEntry> world_legend() {
  return {{"building (no fly, no sight)", kBuilding, Swatch::fill},
          {"no-fly zone (seen into)", kNoFlyZone, Swatch::outline},
          {"sight blocker (overflown)", kSightBlocker, Swatch::fill},
          {"finish area", kFinishArea, Swatch::fill},
          {"road", kRoad, Swatch::line},
          {"danger: prior, cost radius", kDanger, Swatch::ring},
          {"target: prior, classify radius", kTarget, Swatch::ring},
          {"start", kStart, Swatch::triangle}};
}

void world_picture(Canvas& canvas, const Mission& mission) {
  canvas.set_world(mission.bounds);
  draw_world(canvas, mission);
  canvas.title(mission.name + ": the world");
  canvas.scale_bar();
  canvas.legend(world_legend());
  canvas.finish();
}

}  // namespace aloft::plot
