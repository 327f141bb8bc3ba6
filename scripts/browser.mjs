// The browser the Playwright tests and the browser benchmarks drive: Debian's
// chromium-headless-shell, Chromium's own headless build (Blink, V8 and ANGLE's SwiftShader as in
// the full browser, without its window, profile and UI). It is the build Playwright itself runs
// headless tests in; each fresh page costs it about half the CPU of the full browser in headless
// mode (1.2 s against 2.3 s on the 2-thread Zen 3 machine), which a 2-core machine running 103
// browser tests feels. COBWEB_CHROMIUM=/usr/bin/chromium runs them in the full browser instead.
// Node built-ins only: the set-up reads this before `npm install`.
export const DEFAULT_CHROMIUM = '/usr/bin/chromium-headless-shell';
export const CHROMIUM = process.env.COBWEB_CHROMIUM || DEFAULT_CHROMIUM;
/** The Debian package that puts DEFAULT_CHROMIUM there. */
export const CHROMIUM_PACKAGE = 'chromium-headless-shell';
