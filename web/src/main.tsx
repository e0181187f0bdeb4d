import { render } from "preact";
import { App } from "./ui/App";
import "uplot/dist/uPlot.min.css";
import "./style.css";

render(<App />, document.getElementById("app")!);
// first paint of the app shell (the benchmark reads it)
requestAnimationFrame(() => { (window as unknown as { __vssFirstPaint: number }).__vssFirstPaint = performance.now(); });
