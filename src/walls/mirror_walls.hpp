#pragma once
// Mirror-particle walls (docs/method.md section 9, Colagrossi & Landrini 2003). The tank's
// walls are the planes x = 0, x = L and z = 0, with no particles of their own. Each step,
// before the cell sort, every fluid particle within 2h plus the list's largest skin of a
// wall gets an image across it (two single images and a double one within reach of a
// corner). An image is a dummy particle anchored to its fluid particle: it has the same
// mass, and copies its density and pressure whenever dummies copy their anchor
// (copy_to_dummies), so in ISPH it folds into that particle's PPE column (the
// homogeneous Neumann condition). Its velocity is the mirrored one with the normal
// component reversed; with slip = "no-slip" the laminar viscous terms see the tangential
// component reversed too (ps.noslip_ux / uz), the rest of the scheme does not. A free-surface particle (P = 0)
// next to a wall has a P = 0 image that does not push it away, so the toe of a surge can
// cross a wall plane within a step: it is reflected back at the start of the next one,
// and the run counts these bounces.
//
// Images carry ids from World::persistent_count on; result files hold only the particles
// below it.
namespace wisp {

struct World;

// Reflects fluid that has crossed a wall plane back into the tank (counted in
// World::mirror_bounces), removes the last step's images and makes this step's.
void regenerate_mirror_images(World& w);

// Moves every image to the mirror position and velocity of its fluid particle, after a
// scheme has moved the fluid inside a step.
void refresh_mirror_images(World& w);

}  // namespace wisp
