// What a browser without WebGPU sees instead of a blank canvas.

export function showNoWebGPU(reason: string): void {
  const el = document.createElement('section');
  el.id = 'no-webgpu';
  el.innerHTML = `
    <div>
      <h1>This browser cannot run Worldframe: WebGPU is not available</h1>
      <p>Worldframe draws the globe and the robot scene with WebGPU, which this browser does not
      provide (<span class="reason"></span>).</p>
      <p>Use a browser with WebGPU: Chrome or Edge 113 or newer on Windows, macOS or ChromeOS;
      Chrome on Linux or Android with WebGPU enabled; Safari 26 or newer; or Firefox 141 or newer
      on Windows. If you already use one of these, check that hardware acceleration is on
      (<code>chrome://gpu</code> shows whether WebGPU is enabled).</p>
    </div>`;
  el.querySelector('.reason')!.textContent = reason;
  document.body.append(el);
  document.getElementById('view')?.remove();
}
