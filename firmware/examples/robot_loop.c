/* The robot's side wired together, as a CM-530 program would do it: bytes from the Zigbee UART
 * go through the decoder into the session; a new command starts a motion; retransmissions get
 * the status again; the watchdog stops the motors. The HAL functions are the board's (UART5
 * for the ZIG-110A, the motion-page player, the sensor reads, a random number from the ADC's
 * noise): declared here, defined there. A new session (a PC's HELLO) stops any motion and
 * answers with the WELCOME; sensor frames stream only while there is a session.
 * scripts/firmware-size compiles this for the STM32F103 to report the code and RAM it needs. */
#include "pfnav_link.h"

void hal_uart_write(const uint8_t* bytes, size_t size);
void hal_start_motion(uint8_t motion, int16_t angle_cdeg);
void hal_stop_motors(void);
void hal_read_sensors(pfl_sensor* m);
uint32_t hal_random(void);

static pfl_decoder decoder;
static pfl_robot session;
static pfl_frame frame;
static uint8_t out[PFL_MAX_FRAME];

void robot_link_init(uint32_t now_ms) {
  pfl_decoder_init(&decoder);
  pfl_robot_init(&session, 500, now_ms, NULL); /* or the pre-shared key's 16 bytes */
}

static void send(void) {
  size_t n = pfl_encode(&frame, session.key, out, sizeof out);
  if (n > 0) hal_uart_write(out, n);
}

/* Every received byte. */
void robot_link_byte(uint8_t byte, uint32_t now_ms) {
  pfl_command command;
  if (!pfl_decoder_push(&decoder, byte)) return;
  while (pfl_decoder_next(&decoder, &frame)) {
    switch (pfl_robot_receive(&session, &frame, now_ms, hal_random(), &command)) {
      case PFL_ROBOT_SESSION:
        hal_stop_motors();
        pfl_robot_welcome_frame(&session, &frame);
        send();
        break;
      case PFL_ROBOT_WELCOME:
        pfl_robot_welcome_frame(&session, &frame);
        send();
        break;
      case PFL_ROBOT_EXECUTE:
        hal_start_motion(command.motion, command.angle_cdeg);
        pfl_robot_status_frame(&session, &frame);
        send();
        break;
      case PFL_ROBOT_REPLY:
        pfl_robot_status_frame(&session, &frame);
        send();
        break;
      default:
        break;
    }
  }
}

/* The main loop's tick: the watchdog, the end of a motion, the sensor stream. */
void robot_link_tick(uint32_t now_ms, int motion_ended, uint8_t outcome, int send_sensors) {
  pfl_sensor sensors;
  if (session.session == 0) return; /* no PC yet */
  if (pfl_robot_watchdog(&session, now_ms)) hal_stop_motors();
  if (motion_ended) {
    pfl_robot_finish(&session, 0, 0, 0, outcome);
    pfl_robot_status_frame(&session, &frame);
    send();
  }
  if (send_sensors) {
    hal_read_sensors(&sensors);
    if (session.stopped) sensors.flags |= PFL_FLAG_STOPPED;
    pfl_robot_sensor_frame(&session, &sensors, &frame);
    send();
  }
}
