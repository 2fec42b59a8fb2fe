/* The robot's program, the same on every board: the PC's frames go through the link library's
 * decoder into its session; a new command starts a motion on the board, retransmissions get the
 * status again, a new session (a PC's HELLO) stops the body and answers WELCOME, the watchdog
 * stops the body when the PC goes quiet, and sensor frames stream every 38 ms of robot time
 * while there is a session (the Sharp sensor's period). Nothing allocates; the loop never
 * blocks on the PC. */
#include "board.h"
#include "pfnav_dxl.h"
#include "pfnav_link.h"

#define WATCHDOG_MS 500u
#define SENSOR_PERIOD_MS 38u
#define MOTION_POLL_MS 10u
#define REPORT_PERIOD_MS 1000u

static pfl_decoder decoder;
static pfl_robot session;
static pfl_frame frame;
static uint8_t out[PFL_MAX_FRAME];
static uint8_t in[64];
static int running;

static void send(void) {
  const size_t n = pfl_encode(&frame, session.key, out, sizeof out);
  if (n > 0) board_link_write(out, n);
}

static void send_sensors(void) {
  pfl_sensor sensors;
  if (!board_read_sensors(&sensors)) return; /* the board counts what went wrong */
  if (session.stopped) sensors.flags |= PFL_FLAG_STOPPED;
  pfl_robot_sensor_frame(&session, &sensors, &frame);
  send();
}

static void execute(const pfl_command* c) {
  if (!board_start_motion(c->motion, c->angle_cdeg)) {
    pfl_robot_finish(&session, 0, 0, 0, PFL_OUT_REFUSED);
    running = 0;
  } else {
    running = 1;
  }
  pfl_robot_status_frame(&session, &frame);
  send();
}

static void receive(const pfl_frame* f, uint32_t now) {
  pfl_command command;
  switch (pfl_robot_receive(&session, f, now, board_random(), &command)) {
    case PFL_ROBOT_SESSION:
      board_stop(1);
      running = 0;
      pfl_robot_welcome_frame(&session, &frame);
      send();
      send_sensors();
      break;
    case PFL_ROBOT_WELCOME:
      pfl_robot_welcome_frame(&session, &frame);
      send();
      break;
    case PFL_ROBOT_EXECUTE:
      execute(&command);
      break;
    case PFL_ROBOT_REPLY:
      pfl_robot_status_frame(&session, &frame);
      send();
      break;
    default:
      break;
  }
}

static void report(void) {
  uint32_t c[BODY_FW_COUNT];
  c[BODY_FW_FRAMES] = decoder.stats.frames;
  c[BODY_FW_CRC_ERRORS] = decoder.stats.crc_errors;
  c[BODY_FW_HEADER_ERRORS] = decoder.stats.header_errors;
  c[BODY_FW_DROPPED_BYTES] = decoder.stats.dropped_bytes;
  c[BODY_FW_COMMANDS] = session.commands;
  c[BODY_FW_DUPLICATES] = session.duplicates;
  c[BODY_FW_STALE] = session.stale + session.rejected;
  c[BODY_FW_WATCHDOG_STOPS] = session.watchdog_stops;
  c[BODY_FW_SESSIONS] = session.sessions;
  c[BODY_FW_FOREIGN] = session.foreign + session.unauthenticated;
  c[BODY_FW_REFUSED_HELLOS] = session.refused_hellos;
  c[BODY_FW_BUS_ERRORS] = 0; /* the board's own: it adds them */
  c[BODY_FW_RX_OVERRUNS] = 0;
  board_report(c, BODY_FW_COUNT);
}

int main(void) {
  uint32_t next_sensors, next_poll, next_report;
  board_init();
  pfl_decoder_init(&decoder);
  pfl_robot_init(&session, WATCHDOG_MS, board_ms(), 0);
  next_sensors = next_poll = next_report = board_ms();
  for (;;) {
    size_t n, i;
    uint32_t now = board_ms();
    while ((n = board_link_read(in, sizeof in)) > 0) { /* all that came while the body answered */
      for (i = 0; i < n; ++i) {
        pfl_decoder_push(&decoder, in[i]);
        while (pfl_decoder_next(&decoder, &frame)) receive(&frame, now);
      }
      now = board_ms();
    }
    if ((int32_t)(now - next_report) >= 0) {
      report();
      next_report = now + REPORT_PERIOD_MS;
    }
    if (session.session == 0) { /* no PC yet */
      board_idle();
      continue;
    }
    if (pfl_robot_watchdog(&session, now)) { /* the PC went quiet: hold still */
      board_stop(0);
      if (running) pfl_robot_finish(&session, 0, 0, 0, PFL_OUT_ABORTED);
      running = 0;
    }
    if (running && (int32_t)(now - next_poll) >= 0) {
      pfl_status result;
      next_poll = now + MOTION_POLL_MS;
      if (board_motion_ended(&result)) {
        running = 0;
        pfl_robot_finish(&session, result.duration_ms, result.moved_mm, result.steps,
                         result.outcome);
        pfl_robot_status_frame(&session, &frame);
        send();
        send_sensors(); /* what the robot senses now that the motion is over */
        next_sensors = now + SENSOR_PERIOD_MS;
      }
    }
    if ((int32_t)(now - next_sensors) >= 0) {
      send_sensors();
      next_sensors = now + SENSOR_PERIOD_MS;
    }
    board_idle();
  }
}
