/* The motion-page player (see pfnav_motion.h). */
#include "pfnav_motion.h"

#include <string.h>

#define TICK_GUARD 64u /* phases ended in one tick at most: zero-length loops wait for the next */

static const pfm_page* page_of(const pfm_player* p, uint8_t n) {
  const pfm_book* b = p->book;
  const pfm_page* page;
  if (n == PFM_NO_PAGE || n >= b->page_count) return NULL;
  page = &b->pages[n];
  /* A book is generated and checked, but a bad link must end a motion, never read past it. */
  if (page->repeat == 0 || (uint32_t)page->first_step + page->step_count > b->step_count)
    return NULL;
  return page;
}

static uint32_t scaled(uint32_t ms, uint16_t speed_x100) {
  return speed_x100 == 0 ? ms : ms * 100u / speed_x100;
}

static int driven(const pfm_player* p, unsigned id) {
  return (p->book->enabled >> id) & 1u;
}

static void begin_move(pfm_player* p, uint32_t length_ms) {
  memcpy(p->from, p->pose, sizeof p->from);
  p->phase = PFM_MOVING;
  p->phase_ms = 0;
  p->phase_length_ms = length_ms;
}

static void begin_step(pfm_player* p, const pfm_page* page) {
  const pfm_step* s = &p->book->steps[page->first_step + p->step];
  unsigned i;
  for (i = 0; i < PFM_IDS; ++i) p->target[i] = driven(p, i) ? s->goal[i] : p->pose[i];
  begin_move(p, scaled(s->time_ms, page->speed_x100));
}

static void end(pfm_player* p, int broken) {
  p->phase = PFM_IDLE;
  p->broken = (uint8_t)(p->broken | broken);
}

/* The page that follows one whose passes are over: EXIT when a stop was asked for. */
static uint8_t follow(pfm_player* p, const pfm_page* page) {
  if (!p->stop_asked) return page->next;
  p->stop_asked = 0;
  p->stop_after = 0;
  return page->exit;
}

/* Enters page n at its first step (through pages without steps); 0 when the motion ends. */
static int enter(pfm_player* p, uint8_t n) {
  unsigned hops;
  for (hops = 0; hops < PFM_MAX_CHAIN; ++hops) {
    const pfm_page* page;
    if (n == PFM_NO_PAGE) {
      end(p, 0);
      return 0;
    }
    if ((page = page_of(p, n)) == NULL) {
      end(p, 1);
      return 0;
    }
    p->page = n;
    p->step = 0;
    p->pass = 0;
    ++p->pages_begun;
    if (p->stop_after != 0 && p->pages_begun >= p->stop_after) p->stop_asked = 1;
    if (page->step_count > 0) {
      begin_step(p, page);
      return 1;
    }
    n = follow(p, page);
  }
  end(p, 1); /* a chain of empty pages that does not end */
  return 0;
}

/* The step after the one whose pause ended: the page's next step, its next pass, or the page
 * its links lead to. */
static void advance(pfm_player* p) {
  const pfm_page* page = page_of(p, p->page);
  if (page == NULL) { /* the pan (no page), or a book changed under the player */
    end(p, p->page != PFM_NO_PAGE);
    return;
  }
  if (++p->step < page->step_count) {
    begin_step(p, page);
    return;
  }
  p->step = 0;
  if (++p->pass < page->repeat) {
    begin_step(p, page);
    return;
  }
  (void)enter(p, follow(p, page));
}

static void interpolate(pfm_player* p) {
  unsigned i;
  for (i = 0; i < PFM_IDS; ++i) {
    const int32_t d = (int32_t)p->target[i] - (int32_t)p->from[i];
    p->pose[i] =
        (uint16_t)((int32_t)p->from[i] + (int32_t)((int64_t)d * p->phase_ms / p->phase_length_ms));
  }
}

void pfm_init(pfm_player* p, const pfm_book* book, const uint16_t pose[PFM_IDS]) {
  memset(p, 0, sizeof *p);
  p->book = book;
  p->motion = 0xFFu;
  memcpy(p->pose, pose, sizeof p->pose);
  memcpy(p->target, pose, sizeof p->target);
}

/* A new motion from the pose the servos hold: nothing asked of the last one carries over. */
static void begin_motion(pfm_player* p, uint16_t stop_after) {
  p->motion = 0xFFu;
  p->stop_asked = 0;
  p->stop_after = stop_after;
  p->pages_begun = 0;
  p->elapsed_ms = 0;
  p->broken = 0;
}

int pfm_play(pfm_player* p, uint8_t page, uint16_t stop_after) {
  if (page_of(p, page) == NULL) return 0;
  begin_motion(p, stop_after);
  return enter(p, page) || !p->broken;
}

static uint16_t turn_pages(const pfm_motion* m, int16_t angle_cdeg, int around) {
  uint32_t angle = (uint32_t)(angle_cdeg < 0 ? -(int32_t)angle_cdeg : angle_cdeg);
  uint32_t pages;
  if (around && angle == 0) angle = 18000u;
  if (m->cdeg_per_page == 0) return m->pages;
  pages = (angle + m->cdeg_per_page / 2u) / m->cdeg_per_page;
  return (uint16_t)(pages == 0 ? 1u : pages > 0xFFFFu ? 0xFFFFu : pages);
}

static int start_pan(pfm_player* p, int16_t angle_cdeg) {
  const uint8_t id = p->book->pan_servo;
  int32_t goal = 512 + angle_cdeg / (int32_t)PFM_PAN_UNIT_CDEG;
  uint32_t travel;
  if (id >= PFM_IDS) return 0;
  goal = goal < 0 ? 0 : goal > 1023 ? 1023 : goal;
  memcpy(p->target, p->pose, sizeof p->target);
  p->target[id] = (uint16_t)goal;
  travel = (uint32_t)(goal > p->pose[id] ? goal - p->pose[id] : p->pose[id] - goal);
  p->page = PFM_NO_PAGE;
  begin_motion(p, 0);
  begin_move(p, travel * PFM_PAN_UNIT_CDEG * 1000u / PFM_PAN_CDEG_PER_S);
  return 1;
}

int pfm_start_motion(pfm_player* p, uint8_t motion, int16_t angle_cdeg) {
  const pfm_motion* m;
  uint16_t pages;
  int started;
  if (motion >= PFM_MOTIONS) return 0;
  m = &p->book->motions[motion];
  if (motion == PFM_PAN) {
    started = start_pan(p, angle_cdeg);
  } else {
    if (m->page == PFM_NO_PAGE) return 0;
    pages = motion >= PFM_TURN_LEFT && motion <= PFM_TURN_AROUND
                ? turn_pages(m, angle_cdeg, motion == PFM_TURN_AROUND)
                : m->pages;
    started = pfm_play(p, m->page, pages);
  }
  if (started) p->motion = motion;
  return started;
}

void pfm_ask_stop(pfm_player* p) {
  if (p->phase != PFM_IDLE) p->stop_asked = 1;
}

void pfm_halt(pfm_player* p) {
  memcpy(p->target, p->pose, sizeof p->target);
  p->phase = PFM_IDLE;
  p->stop_asked = 0;
  p->stop_after = 0;
}

int pfm_tick(pfm_player* p, uint32_t dt_ms) {
  unsigned guard;
  for (guard = 0; guard < TICK_GUARD && p->phase != PFM_IDLE; ++guard) {
    const uint32_t left = p->phase_length_ms - p->phase_ms;
    if (dt_ms < left) {
      p->phase_ms += dt_ms;
      p->elapsed_ms += dt_ms;
      if (p->phase == PFM_MOVING) interpolate(p);
      return 1;
    }
    dt_ms -= left;
    p->elapsed_ms += left;
    if (p->phase == PFM_MOVING) {
      const pfm_page* page = page_of(p, p->page);
      const pfm_step* s = page ? &p->book->steps[page->first_step + p->step] : NULL;
      memcpy(p->pose, p->target, sizeof p->pose);
      p->phase = PFM_PAUSING;
      p->phase_ms = 0;
      p->phase_length_ms = s ? scaled(s->pause_ms, page->speed_x100) : 0u;
    } else {
      advance(p);
    }
  }
  return p->phase != PFM_IDLE;
}

uint16_t pfm_nominal_mm(const pfm_player* p) {
  uint32_t mm;
  if (p->motion > PFM_WALK_LONG) return 0; /* not a walk */
  mm = (uint32_t)p->book->motions[p->motion].mm_per_page * p->book->motions[p->motion].pages;
  return (uint16_t)(mm > 0xFFFFu ? 0xFFFFu : mm);
}
