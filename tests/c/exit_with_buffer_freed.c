/*
 * exit_with_buffer_freed.c: a program may free its OSMesa buffer and then end with the
 * context still current, or destroy the context after freeing it. minigl must not
 * read or write the freed memory then (thread exit, process exit and destroy are not
 * flush points into caller memory; drawing still queued is dropped).
 *
 * The buffers are 1 MiB or more, which glibc's malloc serves with mmap and gives back
 * to the system at free: a late write faults at once, even without valgrind (the Rust
 * harness also runs this program under valgrind when it is installed).
 *
 * - A worker thread renders into a BGRA buffer (converted at flush points) and a
 *   bottom-up RGBA one (rendered in place), leaves drawing queued in both, frees both
 *   buffers and exits with the last context current. The main thread then destroys
 *   both contexts.
 * - The main thread renders into an RGBA buffer, checks a pixel after glFinish, queues
 *   more drawing, frees the buffer and returns from main with the context current.
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <pthread.h>
#include <stdlib.h>

#include "check.h"

#define SIZE 512

static OSMesaContext worker_contexts[2];

static void draw_triangle(void) {
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(-1, -1);
    glColor3f(0, 1, 0);
    glVertex2f(1, -1);
    glColor3f(0, 0, 1);
    glVertex2f(0, 1);
    glEnd();
}

static void *worker(void *unused) {
    (void)unused;
    static const GLenum formats[2] = {OSMESA_BGRA, OSMESA_RGBA};
    GLubyte *buffers[2];
    for (int i = 0; i < 2; i++) {
        worker_contexts[i] = OSMesaCreateContextExt(formats[i], 24, 8, 0, NULL);
        CHECK(worker_contexts[i] != NULL, "OSMesaCreateContextExt(%d)", i);
        buffers[i] = malloc(SIZE * SIZE * 4);
        CHECK(buffers[i] != NULL, "malloc");
        CHECK(OSMesaMakeCurrent(worker_contexts[i], buffers[i], GL_UNSIGNED_BYTE, SIZE, SIZE),
              "OSMesaMakeCurrent(%d)", i);
        draw_triangle();
    }
    /* Switching contexts was a flush point for the first; now both buffers go, with
     * drawing queued for the second, which stays current as the thread exits. */
    draw_triangle();
    free(buffers[0]);
    free(buffers[1]);
    return NULL;
}

int main(void) {
    pthread_t thread;
    CHECK(pthread_create(&thread, NULL, worker, NULL) == 0, "pthread_create");
    CHECK(pthread_join(thread, NULL) == 0, "pthread_join");
    OSMesaDestroyContext(worker_contexts[0]);
    OSMesaDestroyContext(worker_contexts[1]);

    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    CHECK(ctx != NULL, "OSMesaCreateContextExt");
    GLubyte *buffer = malloc(SIZE * SIZE * 4);
    CHECK(buffer != NULL, "malloc");
    CHECK(OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE), "OSMesaMakeCurrent");
    draw_triangle();
    glFinish();
    /* The top-left pixel (rows bottom-up) is outside the triangle: the clear colour. */
    const GLubyte *corner = buffer + (size_t)(SIZE - 1) * SIZE * 4;
    CHECK(corner[0] == 64 && corner[1] == 128 && corner[2] == 191 && corner[3] == 255,
          "corner = %d %d %d %d", corner[0], corner[1], corner[2], corner[3]);
    draw_triangle();
    free(buffer);
    printf("exit_with_buffer_freed: ok\n");
    return 0;
}
