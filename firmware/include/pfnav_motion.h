/* The motion-page player: the poses of a RoboPlus Motion file (.mtn, converted to C by
 * firmware/tools/mtn-to-c.py) played on the servos, and pfnav's nine motions mapped onto its
 * pages. C99, no malloc, no floating point, no I/O: the board sends the pose to the servos.
 *
 * A page is steps (a goal position per servo, a move time, a pause after it), played `repeat`
 * times, then its NEXT page follows (0: the motion ends). A stop asked for while a page plays
 * takes effect when the page ends: its EXIT page follows instead (0: it ends there). Walking is
 * a chain of pages that loops through NEXT links, so a walk of n pages asks for the stop once n
 * pages have begun, and the chain leaves through the EXIT page of the page playing then
 * (docs/body-bus.md, "The CM-530's motions"). Between steps each servo's goal moves linearly
 * from the pose it had to the step's goal over the step's time divided by the page's speed. */
#ifndef PFNAV_MOTION_H
#define PFNAV_MOTION_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PFM_IDS 26u           /* servo ids 0..25, as a .mtn file lists them */
#define PFM_NO_PAGE 0u        /* page numbers start at 1 */
#define PFM_MAX_CHAIN 16u     /* pages without a step entered in one tick before giving up */
#define PFM_PAN_UNIT_CDEG 29u /* an AX-12A's position unit: 0.29 degree */
#define PFM_PAN_CDEG_PER_S 30000u

typedef struct {
  uint16_t goal[PFM_IDS]; /* 0..1023 */
  uint16_t pause_ms, time_ms;
} pfm_step;

typedef struct {
  uint8_t next, exit, repeat; /* repeat >= 1 */
  uint8_t step_count;
  uint16_t speed_x100; /* 100: the step times as written */
  uint16_t first_step; /* index into the book's steps */
} pfm_page;

/* How one of pfnav's motions (pfl_command's, in pfnav::robot::Motion's order) is played. */
typedef struct {
  uint8_t page;           /* the first page; 0: the book has no such motion (refused) */
  uint8_t pages;          /* pages begun before the stop is asked for (walks) */
  uint16_t cdeg_per_page; /* turns: the pages come from the angle (|angle| / this) */
  uint16_t mm_per_page;   /* walks: the nominal length reported (the board cannot measure) */
} pfm_motion;

/* pfnav's motions, in pfnav::robot::Motion's order (pfl_command's motion). */
#define PFM_WALK_SHORT 0u
#define PFM_WALK_LONG 2u
#define PFM_TURN_LEFT 3u
#define PFM_TURN_AROUND 5u
#define PFM_PAN 6u /* the camera pan: a servo's goal, not a page */
#define PFM_MOTIONS 9u

typedef struct {
  const pfm_page* pages; /* pages[0] is unused: page numbers start at 1 */
  uint16_t page_count;   /* including pages[0] */
  const pfm_step* steps;
  uint16_t step_count;
  uint32_t enabled; /* bit i: servo id i is driven */
  pfm_motion motions[PFM_MOTIONS];
  uint8_t pan_servo; /* 0xFF: no pan servo */
} pfm_book;

typedef enum { PFM_IDLE, PFM_MOVING, PFM_PAUSING } pfm_phase;

typedef struct {
  const pfm_book* book;
  uint16_t pose[PFM_IDS];   /* the goal of every servo now: what the board sends */
  uint16_t from[PFM_IDS];   /* the pose the step started from */
  uint16_t target[PFM_IDS]; /* the step's goal */
  uint8_t motion;           /* pfnav's motion playing (0xFF: a page played by pfm_play) */
  uint8_t page, step, pass, phase;
  uint8_t stop_asked;
  uint16_t stop_after;  /* pages begun before the stop is asked for; 0: not planned */
  uint16_t pages_begun; /* since the motion started */
  uint32_t phase_ms, phase_length_ms;
  uint32_t elapsed_ms; /* since the motion started */
  uint8_t broken;      /* the motion ended on a bad page link or an endless empty chain */
} pfm_player;

/* A player at rest holding pose (the servos' positions read at start, or the book's first
 * step). */
void pfm_init(pfm_player* p, const pfm_book* book, const uint16_t pose[PFM_IDS]);
/* Plays page; after stop_after pages have begun the stop is asked for (0: never). 0 when the
 * page does not exist. */
int pfm_play(pfm_player* p, uint8_t page, uint16_t stop_after);
/* Starts one of pfnav's motions as the book maps it; 0 when the book has no such motion. */
int pfm_start_motion(pfm_player* p, uint8_t motion, int16_t angle_cdeg);
/* The motion leaves through the EXIT page when the page playing ends. */
void pfm_ask_stop(pfm_player* p);
/* Stops now: every servo holds the pose it was sent last. */
void pfm_halt(pfm_player* p);
/* Advances the motion by dt_ms and updates pose; 1 while it plays. */
int pfm_tick(pfm_player* p, uint32_t dt_ms);
/* The walk length to report for the motion that ended: the mapped length per page times the
 * pages asked for (nominal: the board cannot measure its steps). */
uint16_t pfm_nominal_mm(const pfm_player* p);

#ifdef __cplusplus
}
#endif

#endif
