/* The motion-page player on the test book (tests/motions/sample.mtn and sample.map, converted by
 * tools/mtn-to-c.py at build time): interpolation, repeats, NEXT and EXIT links, walks of n pages,
 * turns by angle, the pan, a halt, a chain that never ends, and the SYNC WRITE the board sends.
 * The sample's pages are invented for the test; the times below follow from them by hand.
 * Exit status 0 when all pass. Host only (uses stdio). */
#include <stdio.h>
#include <string.h>

#include "pfnav_dxl.h"
#include "pfnav_motion.h"

extern const pfm_book pfm_stock_book;

static int failures = 0;

#define CHECK(cond)                                                       \
  do {                                                                    \
    if (!(cond)) {                                                        \
      fprintf(stderr, "test_motion.c:%d: failed: %s\n", __LINE__, #cond); \
      ++failures;                                                         \
    }                                                                     \
  } while (0)

static uint16_t zero[PFM_IDS];

static void fresh(pfm_player* p) {
  pfm_init(p, &pfm_stock_book, zero);
}

/* Ticks in 10 ms steps until the motion ends; its length in ms (capped at limit). */
static uint32_t play_out(pfm_player* p, uint32_t limit) {
  uint32_t t = 0;
  while (t < limit && pfm_tick(p, 10)) t += 10;
  return t + 10;
}

static void interpolates_from_the_pose_it_had(void) {
  pfm_player p;
  fresh(&p);
  CHECK(pfm_play(&p, 1, 0)); /* Init: every driven servo to 512 in 1 s */
  CHECK(pfm_tick(&p, 500));
  CHECK(p.pose[1] == 256 && p.pose[18] == 256);
  CHECK(p.pose[0] == 0 && p.pose[19] == 0); /* not driven */
  CHECK(pfm_tick(&p, 499));
  CHECK(!pfm_tick(&p, 1)); /* the pause (0) and the end: nothing follows */
  CHECK(p.pose[1] == 512 && p.pose[0] == 0);
}

static void a_walk_leaves_through_the_exit_of_its_last_page(void) {
  pfm_player p;
  fresh(&p);
  /* W_start (2 x 100 ms), W_loop once (2 x 100 ms at speed 2), then W_end's 200 ms. */
  CHECK(pfm_start_motion(&p, 0, 0));
  CHECK(play_out(&p, 10000) == 500);
  CHECK(p.pages_begun == 3 && p.page == 4);
  CHECK(pfm_nominal_mm(&p) == 60);
  fresh(&p);
  CHECK(pfm_start_motion(&p, 2, 0)); /* the long walk: W_loop seven times */
  CHECK(play_out(&p, 10000) == 200 + 7 * 100 + 200);
  CHECK(p.pages_begun == 9 && !p.broken);
}

static void a_turn_plays_as_many_pages_as_its_angle_needs(void) {
  pfm_player p;
  fresh(&p);
  /* 45 degrees at 15 per page: Turn three times (2 passes of 100 + 50 ms), then its exit, Init. */
  CHECK(pfm_start_motion(&p, 3, 4500));
  CHECK(play_out(&p, 10000) == 3 * 300 + 1000);
  CHECK(p.pages_begun == 4);
  fresh(&p);
  CHECK(pfm_start_motion(&p, 4, -1000)); /* 10 degrees: one page at least */
  CHECK(play_out(&p, 10000) == 300 + 1000);
  fresh(&p);
  CHECK(pfm_start_motion(&p, 5, 0)); /* around: 180 degrees, 12 pages */
  CHECK(play_out(&p, 100000) == 12 * 300 + 1000);
}

static void pages_without_steps_lead_on_and_an_endless_chain_ends_broken(void) {
  pfm_player p;
  fresh(&p);
  CHECK(pfm_start_motion(&p, 8, 0)); /* get up: an empty page, then Getup */
  CHECK(p.page == 7);
  CHECK(play_out(&p, 10000) == 300 + 300 + 100);
  fresh(&p);
  CHECK(!pfm_play(&p, 8, 0)); /* Lost: empty, NEXT to itself */
  CHECK(p.broken && p.phase == PFM_IDLE);
  CHECK(!pfm_play(&p, 9, 0) && !pfm_play(&p, 0, 0)); /* no such pages */
}

static void motions_the_book_lacks_are_refused(void) {
  pfm_player p;
  fresh(&p);
  CHECK(!pfm_start_motion(&p, 7, 0)); /* knock down: not mapped */
  CHECK(!pfm_start_motion(&p, PFM_MOTIONS, 0));
  CHECK(p.phase == PFM_IDLE);
}

static void the_pan_moves_its_servo_alone(void) {
  pfm_player p;
  uint16_t pose[PFM_IDS];
  unsigned i;
  for (i = 0; i < PFM_IDS; ++i) pose[i] = 512;
  pfm_init(&p, &pfm_stock_book, pose);
  CHECK(pfm_start_motion(&p, PFM_PAN, 2900)); /* 29 degrees: 100 units, 96.7 ms at 300 deg/s */
  CHECK(play_out(&p, 10000) == 100);
  CHECK(p.pose[19] == 612 && p.pose[1] == 512);
  CHECK(pfm_start_motion(&p, PFM_PAN, -18000)); /* clamped at the servo's end */
  (void)play_out(&p, 10000);
  CHECK(p.pose[19] == 0);
}

static void a_halt_holds_the_pose_sent_last(void) {
  pfm_player p;
  uint16_t held;
  fresh(&p);
  CHECK(pfm_start_motion(&p, 1, 0));
  CHECK(pfm_tick(&p, 150)); /* half way through W_start's second step */
  held = p.pose[1];
  pfm_halt(&p);
  CHECK(!pfm_tick(&p, 1000));
  CHECK(p.pose[1] == held && held == 550);
}

static void one_long_tick_plays_what_it_spans(void) {
  pfm_player p;
  fresh(&p);
  CHECK(pfm_start_motion(&p, 0, 0));
  CHECK(!pfm_tick(&p, 5000));
  CHECK(p.elapsed_ms == 500 && p.pose[1] == 512);
}

static void a_sync_write_carries_every_goal_in_one_packet(void) {
  static const uint8_t ids[2] = {1, 2};
  static const uint16_t goals[2] = {0x010, 0x3FF};
  static const uint8_t expected[] = {0xFF, 0xFF, 0xFE, 0x0A, 0x83, 0x1E, 0x02,
                                     0x01, 0x10, 0x00, 0x02, 0xFF, 0x03, 0x3F};
  dxl_packet packet;
  uint8_t bytes[DXL_MAX_PACKET];
  uint8_t many[40];
  uint16_t values[40];
  CHECK(dxl_sync_write16(&packet, 30, ids, goals, 2));
  CHECK(dxl_encode(&packet, bytes, sizeof bytes) == sizeof expected);
  CHECK(memcmp(bytes, expected, sizeof expected) == 0);
  memset(many, 1, sizeof many);
  memset(values, 0, sizeof values);
  CHECK(dxl_sync_write16(&packet, 30, many, values, 39));
  CHECK(!dxl_sync_write16(&packet, 30, many, values, 40));
}

int main(void) {
  interpolates_from_the_pose_it_had();
  a_walk_leaves_through_the_exit_of_its_last_page();
  a_turn_plays_as_many_pages_as_its_angle_needs();
  pages_without_steps_lead_on_and_an_endless_chain_ends_broken();
  motions_the_book_lacks_are_refused();
  the_pan_moves_its_servo_alone();
  a_halt_holds_the_pose_sent_last();
  one_long_tick_plays_what_it_spans();
  a_sync_write_carries_every_goal_in_one_packet();
  if (failures == 0) printf("test_motion: all passed\n");
  return failures == 0 ? 0 : 1;
}
