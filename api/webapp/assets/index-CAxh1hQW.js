var bc,Vt,Qg,qr,zd,e0,t0,qc,zl,fa,n0,Df,xh,yh,tc={},nc=[],kv=/acit|ex(?:s|g|n|p|$)|rph|grid|ows|mnc|ntw|ine[ch]|zoo|^ord|itera/i,Ec=Array.isArray;function Er(i,e){for(var t in e)i[t]=e[t];return i}function If(i){i&&i.parentNode&&i.parentNode.removeChild(i)}function Bv(i,e,t){var n,r,s,o={};for(s in e)s=="key"?n=e[s]:s=="ref"?r=e[s]:o[s]=e[s];if(arguments.length>2&&(o.children=arguments.length>3?bc.call(arguments,2):t),typeof i=="function"&&i.defaultProps!=null)for(s in i.defaultProps)o[s]===void 0&&(o[s]=i.defaultProps[s]);return Hl(i,o,n,r,null)}function Hl(i,e,t,n,r){var s={type:i,props:e,key:t,ref:n,__k:null,__:null,__b:0,__e:null,__c:null,constructor:void 0,__v:r??++Qg,__i:-1,__u:0};return r==null&&Vt.vnode!=null&&Vt.vnode(s),s}function lr(i){return i.children}function Gl(i,e){this.props=i,this.context=e}function Ms(i,e){if(e==null)return i.__?Ms(i.__,i.__i+1):null;for(var t;e<i.__k.length;e++)if((t=i.__k[e])!=null&&t.__e!=null)return t.__e;return typeof i.type=="function"?Ms(i):null}function zv(i){if(i.__P&&i.__d){var e=i.__v,t=e.__e,n=[],r=[],s=Er({},e);s.__v=e.__v+1,Vt.vnode&&Vt.vnode(s),Nf(i.__P,s,e,i.__n,i.__P.namespaceURI,32&e.__u?[t]:null,n,t??Ms(e),!!(32&e.__u),r),s.__v=e.__v,s.__.__k[s.__i]=s,a0(n,s,r),e.__e=e.__=null,s.__e!=t&&i0(s)}}function i0(i){if((i=i.__)!=null&&i.__c!=null)return i.__e=i.__c.base=null,i.__k.some(function(e){if(e!=null&&e.__e!=null)return i.__e=i.__c.base=e.__e}),i0(i)}function Hd(i){(!i.__d&&(i.__d=!0)&&qr.push(i)&&!ic.__r++||zd!=Vt.debounceRendering)&&((zd=Vt.debounceRendering)||e0)(ic)}function ic(){try{for(var i,e=1;qr.length;)qr.length>e&&qr.sort(t0),i=qr.shift(),e=qr.length,zv(i)}finally{qr.length=ic.__r=0}}function r0(i,e,t,n,r,s,o,a,c,l,h){var d,f,p,m,E,g,_=n&&n.__k||nc,M=e.length;for(c=Hv(t,e,_,c,M),d=0;d<M;d++)(p=t.__k[d])!=null&&(f=p.__i!=-1&&_[p.__i]||tc,p.__i=d,g=Nf(i,p,f,r,s,o,a,c,l,h),m=p.__e,p.ref&&f.ref!=p.ref&&(f.ref&&Uf(f.ref,null,p),h.push(p.ref,p.__c||m,p)),E==null&&m!=null&&(E=m),4&p.__u?(c=s0(p,c,i),f.__e&&(f.__e=null)):typeof p.type=="function"&&g!==void 0?c=g:m&&(c=m.nextSibling),p.__u&=-7);return t.__e=E,c}function Hv(i,e,t,n,r){var s,o,a,c,l,h=t.length,d=h,f=0;for(i.__k=new Array(r),s=0;s<r;s++)(o=e[s])!=null&&typeof o!="boolean"&&typeof o!="function"?(typeof o=="string"||typeof o=="number"||typeof o=="bigint"||o.constructor==String?o=i.__k[s]=Hl(null,o,null,null,null):Ec(o)?o=i.__k[s]=Hl(lr,{children:o},null,null,null):o.constructor===void 0&&o.__b>0?o=i.__k[s]=Hl(o.type,o.props,o.key,o.ref?o.ref:null,o.__v):i.__k[s]=o,c=s+f,o.__=i,o.__b=i.__b+1,a=null,(l=o.__i=Gv(o,t,c,d))!=-1&&(d--,(a=t[l])&&(a.__u|=2)),a==null||a.__v==null?(l==-1&&(r>h?f--:r<h&&f++),typeof o.type!="function"&&(o.__u|=4)):l!=c&&(l==c-1?f--:l==c+1?f++:(l>c?f--:f++,o.__u|=4))):i.__k[s]=null;if(d)for(s=0;s<h;s++)(a=t[s])!=null&&(2&a.__u)==0&&(a.__e==n&&(n=Ms(a)),c0(a,a));return n}function s0(i,e,t){var n,r;if(typeof i.type=="function"){for(n=i.__k,r=0;n&&r<n.length;r++)n[r]&&(n[r].__=i,e=s0(n[r],e,t));return e}i.__e!=e&&(e&&i.type&&!e.parentNode&&(e=Ms(i)),e=t.insertBefore(i.__e,e||null));do e=e&&e.nextSibling;while(e!=null&&e.nodeType==8);return e}function Gv(i,e,t,n){var r,s,o,a=i.key,c=i.type,l=e[t],h=l!=null&&(2&l.__u)==0;if(l===null&&a==null||h&&a==l.key&&c==l.type)return t;if(n>(h?1:0)){for(r=t-1,s=t+1;r>=0||s<e.length;)if((l=e[o=r>=0?r--:s++])!=null&&(2&l.__u)==0&&a==l.key&&c==l.type)return o}return-1}function Gd(i,e,t){e[0]=="-"?i.setProperty(e,t??""):i[e]=t==null?"":typeof t!="number"||kv.test(e)?t:t+"px"}function Va(i,e,t,n,r){var s,o;e:if(e=="style")if(typeof t=="string")i.style.cssText=t;else{if(typeof n=="string"&&(i.style.cssText=n=""),n)for(e in n)t&&e in t||Gd(i.style,e,"");if(t)for(e in t)n&&t[e]==n[e]||Gd(i.style,e,t[e])}else if(e[0]=="o"&&e[1]=="n")s=e!=(e=e.replace(n0,"$1")),o=e.toLowerCase(),e=o in i||e=="onFocusOut"||e=="onFocusIn"?o.slice(2):e.slice(2),i.l||(i.l={}),i.l[e+s]=t,t?n?t[fa]=n[fa]:(t[fa]=Df,i.addEventListener(e,s?yh:xh,s)):i.removeEventListener(e,s?yh:xh,s);else{if(r=="http://www.w3.org/2000/svg")e=e.replace(/xlink(H|:h)/,"h").replace(/sName$/,"s");else if(e!="width"&&e!="height"&&e!="href"&&e!="list"&&e!="form"&&e!="tabIndex"&&e!="download"&&e!="rowSpan"&&e!="colSpan"&&e!="role"&&e!="popover"&&e in i)try{i[e]=t??"";break e}catch{}typeof t=="function"||(t==null||t===!1&&e[4]!="-"?i.removeAttribute(e):i.setAttribute(e,e=="popover"&&t==1?"":t))}}function Vd(i){return function(e){if(this.l){var t=this.l[e.type+i];if(e[zl]==null)e[zl]=Df++;else if(e[zl]<t[fa])return;return t(Vt.event?Vt.event(e):e)}}}function Nf(i,e,t,n,r,s,o,a,c,l){var h,d,f,p,m,E,g,_,M,S,b,C,R,v,A,B,D=e.type;if(e.constructor!==void 0)return null;128&t.__u&&(c=!!(32&t.__u),s=[a=e.__e=t.__e]),(h=Vt.__b)&&h(e);e:if(typeof D=="function"){d=o.length;try{if(M=e.props,S=D.prototype&&D.prototype.render,b=(h=D.contextType)&&n[h.__c],C=h?b?b.props.value:h.__:n,t.__c?_=(f=e.__c=t.__c).__=f.__E:(S?e.__c=f=new D(M,C):(e.__c=f=new Gl(M,C),f.constructor=D,f.render=Wv),b&&b.sub(f),f.state||(f.state={}),f.__n=n,p=f.__d=!0,f.__h=[],f._sb=[]),S&&f.__s==null&&(f.__s=f.state),S&&D.getDerivedStateFromProps!=null&&(f.__s==f.state&&(f.__s=Er({},f.__s)),Er(f.__s,D.getDerivedStateFromProps(M,f.__s))),m=f.props,E=f.state,f.__v=e,p)S&&D.getDerivedStateFromProps==null&&f.componentWillMount!=null&&f.componentWillMount(),S&&f.componentDidMount!=null&&f.__h.push(f.componentDidMount);else{if(S&&D.getDerivedStateFromProps==null&&M!==m&&f.componentWillReceiveProps!=null&&f.componentWillReceiveProps(M,C),e.__v==t.__v||!f.__e&&f.shouldComponentUpdate!=null&&f.shouldComponentUpdate(M,f.__s,C)===!1){e.__v!=t.__v&&(f.props=M,f.state=f.__s,f.__d=!1),e.__e=t.__e,e.__k=t.__k,e.__k.some(function(O){O&&(O.__=e)}),nc.push.apply(f.__h,f._sb),f._sb=[],f.__h.length&&o.push(f),a=Ms(t);break e}f.componentWillUpdate!=null&&f.componentWillUpdate(M,f.__s,C),S&&f.componentDidUpdate!=null&&f.__h.push(function(){f.componentDidUpdate(m,E,g)})}if(f.context=C,f.props=M,f.__P=i,f.__e=!1,R=Vt.__r,v=0,S)f.state=f.__s,f.__d=!1,R&&R(e),h=f.render(f.props,f.state,f.context),nc.push.apply(f.__h,f._sb),f._sb=[];else do f.__d=!1,R&&R(e),h=f.render(f.props,f.state,f.context),f.state=f.__s;while(f.__d&&++v<25);f.state=f.__s,f.getChildContext!=null&&(n=Er(Er({},n),f.getChildContext())),S&&!p&&f.getSnapshotBeforeUpdate!=null&&(g=f.getSnapshotBeforeUpdate(m,E)),A=h!=null&&h.type===lr&&h.key==null?l0(h.props.children):h,a=r0(i,Ec(A)?A:[A],e,t,n,r,s,o,a,c,l),f.base=e.__e,e.__u&=-161,f.__h.length&&o.push(f),_&&(f.__E=f.__=null)}catch(O){if(o.length=d,e.__v=null,c||s!=null){if(O.then){for(e.__u|=c?160:128;a&&a.nodeType==8&&a.nextSibling;)a=a.nextSibling;s!=null&&(s[s.indexOf(a)]=null),e.__e=a}else if(s!=null)for(B=s.length;B--;)If(s[B])}else e.__e=t.__e;e.__k==null&&(e.__k=t.__k||[]),O.then||o0(e),Vt.__e(O,e,t)}}else s==null&&e.__v==t.__v?(e.__k=t.__k,e.__e=t.__e):a=e.__e=Vv(t.__e,e,t,n,r,s,o,c,l);return(h=Vt.diffed)&&h(e),128&e.__u?void 0:a}function o0(i){i&&(i.__c&&(i.__c.__e=!0),i.__k&&i.__k.some(o0))}function a0(i,e,t){for(var n=0;n<t.length;n++)Uf(t[n],t[++n],t[++n]);Vt.__c&&Vt.__c(e,i),i.some(function(r){try{i=r.__h,r.__h=[],i.some(function(s){s.call(r)})}catch(s){Vt.__e(s,r.__v)}})}function l0(i){return typeof i!="object"||i==null||i.__b>0?i:Ec(i)?i.map(l0):i.constructor!==void 0?null:Er({},i)}function Vv(i,e,t,n,r,s,o,a,c){var l,h,d,f,p,m,E,g=t.props||tc,_=e.props,M=e.type;if(M=="svg"?r="http://www.w3.org/2000/svg":M=="math"?r="http://www.w3.org/1998/Math/MathML":r||(r="http://www.w3.org/1999/xhtml"),s!=null){for(l=0;l<s.length;l++)if((p=s[l])&&"setAttribute"in p==!!M&&(M?p.localName==M:p.nodeType==3)){i=p,s[l]=null;break}}if(i==null){if(M==null)return document.createTextNode(_);i=document.createElementNS(r,M,_.is&&_),a&&(Vt.__m&&Vt.__m(e,s),a=!1),s=null}if(M==null)g===_||a&&i.data==_||(i.data=_);else{if(s=M=="textarea"&&_.defaultValue!=null?null:s&&bc.call(i.childNodes),!a&&s!=null)for(g={},l=0;l<i.attributes.length;l++)g[(p=i.attributes[l]).name]=p.value;for(l in g)p=g[l],l=="dangerouslySetInnerHTML"?d=p:l=="children"||l in _||l=="value"&&"defaultValue"in _||l=="checked"&&"defaultChecked"in _||Va(i,l,null,p,r);for(l in _)p=_[l],l=="children"?f=p:l=="dangerouslySetInnerHTML"?h=p:l=="value"?m=p:l=="checked"?E=p:a&&typeof p!="function"||g[l]===p||Va(i,l,p,g[l],r);if(h)a||d&&(h.__html==d.__html||h.__html==i.innerHTML)||(i.innerHTML=h.__html),e.__k=[];else if(d&&(i.innerHTML=""),r0(e.type=="template"?i.content:i,Ec(f)?f:[f],e,t,n,M=="foreignObject"?"http://www.w3.org/1999/xhtml":r,s,o,s?s[0]:t.__k&&Ms(t,0),a,c),s!=null)for(l=s.length;l--;)If(s[l]);a&&M!="textarea"||(l="value",M=="progress"&&m==null?i.removeAttribute("value"):m!=null&&(m!==i[l]||M=="progress"&&!m||M=="option"&&m!=g[l])&&Va(i,l,m,g[l],r),l="checked",E!=null&&E!=i[l]&&Va(i,l,E,g[l],r))}return i}function Uf(i,e,t){try{if(typeof i=="function"){var n=typeof i.__u=="function";n&&i.__u(),n&&e==null||(i.__u=i(e))}else i.current=e}catch(r){Vt.__e(r,t)}}function c0(i,e,t){var n,r;if(Vt.unmount&&Vt.unmount(i),(n=i.ref)&&(n.current&&n.current!=i.__e||Uf(n,null,e)),(n=i.__c)!=null){if(n.componentWillUnmount)try{n.componentWillUnmount()}catch(s){Vt.__e(s,e)}n.base=n.__P=n.__n=null}if(n=i.__k)for(r=0;r<n.length;r++)n[r]&&c0(n[r],e,t||typeof i.type!="function");t||If(i.__e),i.__c=i.__=i.__e=void 0}function Wv(i,e,t){return this.constructor(i,t)}function Xv(i,e,t){var n,r,s,o;e==document&&(e=document.documentElement),Vt.__&&Vt.__(i,e),r=(n=!1)?null:e.__k,s=[],o=[],Nf(e,i=e.__k=Bv(lr,null,[i]),r||tc,tc,e.namespaceURI,r?null:e.firstChild?bc.call(e.childNodes):null,s,r?r.__e:e.firstChild,n,o),a0(s,i,o),i.props.children=null}bc=nc.slice,Vt={__e:function(i,e,t,n){for(var r,s,o;e=e.__;)if((r=e.__c)&&!r.__)try{if((s=r.constructor)&&s.getDerivedStateFromError!=null&&(r.setState(s.getDerivedStateFromError(i)),o=r.__d),r.componentDidCatch!=null&&(r.componentDidCatch(i,n||{}),o=r.__d),o)return r.__E=r}catch(a){i=a}throw i}},Qg=0,Gl.prototype.setState=function(i,e){var t;t=this.__s!=null&&this.__s!=this.state?this.__s:this.__s=Er({},this.state),typeof i=="function"&&(i=i(Er({},t),this.props)),i&&Er(t,i),i!=null&&this.__v&&(e&&this._sb.push(e),Hd(this))},Gl.prototype.forceUpdate=function(i){this.__v&&(this.__e=!0,i&&this.__h.push(i),Hd(this))},Gl.prototype.render=lr,qr=[],e0=typeof Promise=="function"?Promise.prototype.then.bind(Promise.resolve()):setTimeout,t0=function(i,e){return i.__v.__b-e.__v.__b},ic.__r=0,qc=Math.random().toString(8),zl="__d"+qc,fa="__a"+qc,n0=/(PointerCapture)$|Capture$/i,Df=0,xh=Vd(!1),yh=Vd(!0);var Yv=0;function T(i,e,t,n,r,s){e||(e={});var o,a,c=e;if("ref"in c)for(a in c={},e)a=="ref"?o=e[a]:c[a]=e[a];var l={type:i,props:c,key:t,ref:o,__k:null,__:null,__b:0,__e:null,__c:null,constructor:void 0,__v:--Yv,__i:-1,__u:0,__source:r,__self:s};if(typeof i=="function"&&(o=i.defaultProps))for(a in o)c[a]===void 0&&(c[a]=o[a]);return Vt.vnode&&Vt.vnode(l),l}var Sa,mn,$c,Wd,rc=0,u0=[],Mn=Vt,Xd=Mn.__b,Yd=Mn.__r,qd=Mn.diffed,$d=Mn.__c,Zd=Mn.unmount,Kd=Mn.__;function Of(i,e){Mn.__h&&Mn.__h(mn,i,rc||e),rc=0;var t=mn.__H||(mn.__H={__:[],__h:[]});return i>=t.__.length&&t.__.push({}),t.__[i]}function xt(i){return rc=1,qv(f0,i)}function qv(i,e,t){var n=Of(Sa++,2);if(n.t=i,!n.__c&&(n.__=[f0(void 0,e),function(a){var c=n.__N?n.__N[0]:n.__[0],l=n.t(c,a);c!==l&&(n.__N=[l,n.__[1]],n.__c.setState({}))}],n.__c=mn,!mn.__f)){var r=function(a,c,l){if(!n.__c.__H)return!0;var h=!1,d=n.__c.props!==a;if(n.__c.__H.__.some(function(p){if(p.__N){h=!0;var m=p.__[0];p.__=p.__N,p.__N=void 0,m!==p.__[0]&&(d=!0)}}),s){var f=s.call(this,a,c,l);return h?f||d:f}return!h||d};mn.__f=!0;var s=mn.shouldComponentUpdate,o=mn.componentWillUpdate;mn.componentWillUpdate=function(a,c,l){if(this.__e){var h=s;s=void 0,r(a,c,l),s=h}o&&o.call(this,a,c,l)},mn.shouldComponentUpdate=r}return n.__N||n.__}function gn(i,e){var t=Of(Sa++,3);!Mn.__s&&h0(t.__H,e)&&(t.__=i,t.u=e,mn.__H.__h.push(t))}function oi(i){return rc=5,Zr(function(){return{current:i}},[])}function Zr(i,e){var t=Of(Sa++,7);return h0(t.__H,e)&&(t.__=i(),t.__H=e,t.__h=i),t.__}function $v(){for(var i;i=u0.shift();){var e=i.__H;if(i.__P&&e)try{e.__h.some(Vl),e.__h.some(Sh),e.__h=[]}catch(t){e.__h=[],Mn.__e(t,i.__v)}}}Mn.__b=function(i){mn=null,Xd&&Xd(i)},Mn.__=function(i,e){i&&e.__k&&e.__k.__m&&(i.__m=e.__k.__m),Kd&&Kd(i,e)},Mn.__r=function(i){Yd&&Yd(i),Sa=0;var e=(mn=i.__c).__H;e&&($c===mn?(e.__h=[],mn.__h=[],e.__.some(function(t){t.__N&&(t.__=t.__N),t.u=t.__N=void 0})):(e.__h.some(Vl),e.__h.some(Sh),e.__h=[],Sa=0)),$c=mn},Mn.diffed=function(i){qd&&qd(i);var e=i.__c;e&&e.__H&&(e.__H.__h.length&&(u0.push(e)!==1&&Wd===Mn.requestAnimationFrame||((Wd=Mn.requestAnimationFrame)||Zv)($v)),e.__H.__.some(function(t){t.u&&(t.__H=t.u,t.u=void 0)})),$c=mn=null},Mn.__c=function(i,e){e.some(function(t){try{t.__h.some(Vl),t.__h=t.__h.filter(function(n){return!n.__||Sh(n)})}catch(n){e.some(function(r){r.__h&&(r.__h=[])}),e=[],Mn.__e(n,t.__v)}}),$d&&$d(i,e)},Mn.unmount=function(i){Zd&&Zd(i);var e,t=i.__c;t&&t.__H&&(t.__H.__.some(function(n){try{Vl(n)}catch(r){e=r}}),t.__H=void 0,e&&Mn.__e(e,t.__v))};var Jd=typeof requestAnimationFrame=="function";function Zv(i){var e,t=function(){clearTimeout(n),Jd&&cancelAnimationFrame(e),setTimeout(i)},n=setTimeout(t,35);Jd&&(e=requestAnimationFrame(t))}function Vl(i){var e=mn,t=i.__c;typeof t=="function"&&(i.__c=void 0,t()),mn=e}function Sh(i){var e=mn;i.__c=i.__(),mn=e}function h0(i,e){return!i||i.length!==e.length||e.some(function(t,n){return t!==i[n]})}function f0(i,e){return typeof e=="function"?e(i):e}class Li extends Error{constructor(e,t,n,r={}){super(n||t||`HTTP ${e}`),this.status=e,this.title=t,this.detail=n,this.problem=r}status;title;detail;problem;get errors(){return Array.isArray(this.problem.errors)?this.problem.errors:[]}get report(){return this.problem.report}get isConflict(){return this.status===412||this.status===409}static async from(e){let t={};const n=e.headers.get("content-type")??"";try{n.includes("json")?t=await e.json():t={detail:(await e.text()).slice(0,500)}}catch{}const r=typeof t.title=="string"?t.title:Kv(e.status);let s=typeof t.detail=="string"?t.detail:"";return!s&&e.status===428&&(s="the service requires If-Match on this request"),new Li(e.status,r,s||r,t)}}function Kv(i){return{401:"Unauthorized",403:"Forbidden",404:"Not found",409:"Conflict",412:"Precondition failed",413:"Request body too large",422:"Invalid request",428:"If-Match required",429:"Too many requests",500:"Server error",503:"Service unavailable"}[i]??`HTTP ${i}`}const Zc=(i,e)=>new Promise((t,n)=>{const r=setTimeout(t,i);e?.addEventListener("abort",()=>{clearTimeout(r),n(new DOMException("aborted","AbortError"))},{once:!0})});function Jv(i,e=Date.now()){if(!i)return null;const t=Number(i.trim());if(Number.isFinite(t))return Math.max(0,t);const n=Date.parse(i);return Number.isFinite(n)?Math.max(0,(n-e)/1e3):null}class d0{constructor(e,t=""){this.key=e,this.base=t}key;base;onBusy=null;headers(e={}){return{Authorization:`Bearer ${this.key}`,Accept:"application/json, application/problem+json",...e}}async request(e,t,n={}){const r=n.retries??4;for(let s=0;;s++){const o=this.headers();n.body!==void 0&&(o["Content-Type"]="application/json"),n.ifMatch&&(o["If-Match"]=n.ifMatch);let a;try{a=await fetch(this.base+t,{method:e,headers:o,body:n.body===void 0?void 0:JSON.stringify(n.body),signal:n.signal,cache:"no-store"})}catch(l){if(l.name==="AbortError")throw l;if(s<Math.min(r,2)){await Zc(500*(s+1),n.signal);continue}throw new Li(0,"Network error",`the service did not answer (${l.message})`)}if((a.status===503||a.status===429)&&s<r){const l=Math.min(30,Jv(a.headers.get("Retry-After"))??2**s);this.onBusy?.(l,s+1),await a.body?.cancel().catch(()=>{}),await Zc(l*1e3,n.signal);continue}if(!a.ok)throw await Li.from(a);let c=null;return a.status!==204&&(c=(a.headers.get("content-type")??"").includes("json")?await a.json():await a.text()),{data:c,etag:a.headers.get("ETag"),location:a.headers.get("Location"),status:a.status,headers:a.headers}}}get(e,t){return this.request("GET",e,t)}post(e,t,n){return this.request("POST",e,{...n,body:t})}async listRides(){const e=[];let t=0;for(;t!==null&&e.length<1e4;){const n=await this.get(`/v1/rides?limit=200&offset=${t}`);e.push(...n.data.items),t=n.data.next_offset??null}return e}getRide(e){return this.get(`/v1/rides/${encodeURIComponent(e)}`)}createRide(e){return this.post("/v1/rides",e)}updateRide(e,t,n){if(!n)throw new Li(428,"If-Match required","no ETag for this ride: reload it");return this.request("PUT",`/v1/rides/${encodeURIComponent(e)}`,{body:t,ifMatch:n})}deleteRide(e,t){if(!t)throw new Li(428,"If-Match required","no ETag for this ride: reload it");return this.request("DELETE",`/v1/rides/${encodeURIComponent(e)}`,{ifMatch:t})}listRigs(){return this.get("/v1/rigs")}getRig(e){return this.get(`/v1/rigs/${encodeURIComponent(e)}`)}createRig(e){return this.post("/v1/rigs",e)}schema(e){return this.get(`/v1/schemas/${e}`)}analysis(e,t,n){return this.request("POST",`/v1/analysis/${e}`,{body:t,signal:n,retries:1})}compile(e){return this.post(`/v1/rides/${encodeURIComponent(e)}/compile`)}workspace(e,t){return this.post(`/v1/rigs/${encodeURIComponent(e)}/workspace`,t)}job(e,t){return this.get(`/v1/jobs/${encodeURIComponent(e)}`,{signal:t})}jobs(e){return this.get(`/v1/jobs?${e}`)}cancelJob(e){return this.request("DELETE",`/v1/jobs/${encodeURIComponent(e)}`)}async waitJob(e,t,n,r=150){for(;;){const s=(await this.job(e,n)).data;if(t(s),s.state==="succeeded"||s.state==="failed"||s.state==="cancelled")return s;await Zc(r,n)}}}const Kc={KEY:"vss.apiKey",get(){try{return sessionStorage.getItem(this.KEY)}catch{return null}},set(i){sessionStorage.setItem(this.KEY,i)},clear(){sessionStorage.removeItem(this.KEY)}},fo=Math.PI/180;function p0(i,e,t){const n=i*fo,r=e*fo,s=t*fo,o=Math.cos(n),a=Math.sin(n),c=Math.cos(r),l=Math.sin(r),h=Math.cos(s),d=Math.sin(s);return[o*c,o*l*d-a*h,o*l*h+a*d,a*c,a*l*d+o*h,a*l*h-o*d,-l,c*d,c*h]}function jv(i){const e=Math.max(-1,Math.min(1,-i[6])),t=Math.asin(e);let n,r;return Math.abs(e)<1-1e-12?(n=Math.atan2(i[3],i[0]),r=Math.atan2(i[7],i[8])):(r=0,n=Math.atan2(-i[1],i[4])),[n/fo,t/fo,r/fo]}function Qv(i){const[e,t,n,r,s,o,a,c,l]=i,h=e+s+l;let d,f,p,m;if(h>0){const E=.5/Math.sqrt(h+1);m=.25/E,d=(c-o)*E,f=(n-a)*E,p=(r-t)*E}else if(e>s&&e>l){const E=2*Math.sqrt(1+e-s-l);m=(c-o)/E,d=.25*E,f=(t+r)/E,p=(n+a)/E}else if(s>l){const E=2*Math.sqrt(1+s-e-l);m=(n-a)/E,d=(t+r)/E,f=.25*E,p=(o+c)/E}else{const E=2*Math.sqrt(1+l-e-s);m=(r-t)/E,d=(n+a)/E,f=(o+c)/E,p=.25*E}return[d,f,p,m]}function jd(i,e,t,n){const r=Math.hypot(i,e,t,n)||1;return i/=r,e/=r,t/=r,n/=r,[1-2*(e*e+t*t),2*(i*e-t*n),2*(i*t+e*n),2*(i*e+t*n),1-2*(i*i+t*t),2*(e*t-i*n),2*(i*t-e*n),2*(e*t+i*n),1-2*(i*i+e*e)]}function ex(i,e){return[i[0]*e[0]+i[1]*e[1]+i[2]*e[2],i[3]*e[0]+i[4]*e[1]+i[5]*e[2],i[6]*e[0]+i[7]*e[1]+i[8]*e[2]]}class Mh{constructor(e){this.doc=e,this.n=e.cables.length,this.anchors=e.cables.map(o=>[o.anchor_m[0],o.anchor_m[1],o.anchor_m[2]]),this.attachments=e.cables.map(o=>[o.attachment_m[0],o.attachment_m[1],o.attachment_m[2]]);const t=this.anchors.map(o=>o[2]),n=e.safety??{};this.floorZ=n.floor_z_m??Math.min(...t),this.ceilingZ=n.ceiling_z_m??Math.max(...t),this.box=n.body_box??{center_m:[0,0,.2],half_extents_m:[.2,.2,.2]};const r=n.rider_point_m??[0,0,.35];this.riderPoint=[r[0],r[1],r[2]],this.gravity=e.gravity_m_s2??9.81;const s=e.limits??{};this.limits={length_min_m:s.length_min_m??null,length_max_m:s.length_max_m??null,cable_speed_max_m_s:s.cable_speed_max_m_s??null,cable_accel_max_m_s2:s.cable_accel_max_m_s2??null,cable_jerk_max_m_s3:s.cable_jerk_max_m_s3??null,tension_min_N:s.tension_min_N??null,tension_max_N:s.tension_max_N??null,tension_rate_max_N_s:s.tension_rate_max_N_s??null},this.homePose=e.home_pose??[0,0,1.5,0,0,0]}doc;n;anchors;attachments;floorZ;ceilingZ;box;riderPoint;gravity;limits;homePose;attachmentsWorld(e,t){return this.attachments.map(n=>{const r=ex(t,n);return[e[0]+r[0],e[1]+r[1],e[2]+r[2]]})}lengths(e){const t=p0(e[3],e[4],e[5]);return this.attachmentsWorld([e[0],e[1],e[2]],t).map((n,r)=>{const s=this.anchors[r];return Math.hypot(s[0]-n[0],s[1]-n[1],s[2]-n[2])})}footprint(){const e=this.anchors.map(n=>n[0]),t=this.anchors.map(n=>n[1]);return[Math.min(...e),Math.max(...e),Math.min(...t),Math.max(...t)]}}class tx{constructor(e=500,t=1500){this.limit=e,this.coalesceMs=t}limit;coalesceMs;past=[];future=[];lastKey=null;lastAt=0;push(e,t=null,n=Date.now()){t!==null&&t===this.lastKey&&n-this.lastAt<this.coalesceMs||(this.past.push({state:e,key:t,at:n}),this.past.length>this.limit&&this.past.shift()),this.future=[],this.lastKey=t,this.lastAt=n}seal(){this.lastKey=null}undo(e){const t=this.past.pop();return t?(this.future.push(e),this.lastKey=null,t.state):null}redo(e){const t=this.future.pop();return t===void 0?null:(this.past.push({state:e,key:null,at:0}),this.lastKey=null,t)}get canUndo(){return this.past.length>0}get canRedo(){return this.future.length>0}clear(){this.past=[],this.future=[],this.lastKey=null}}const tn=i=>i.motion!==void 0,nx=["id","revision","created","updated"];function sc(i){const e={};for(const[t,n]of Object.entries(i))nx.includes(t)||(e[t]=n);return e}const ix=["format","rig","output_rate_hz"];function Wa(i,e){if(!i||!e||typeof i.$ref!="string")return i;const t=i.$ref.replace(/^#\/\$defs\//,"");return e.$defs?.[t]}function rx(i,e){return JSON.stringify(i)===JSON.stringify(e)}function Qd(i,e){const t=(r,s,o=!1)=>{if(s=Wa(s,e),Array.isArray(r)){const a=s?.items;return r.map(c=>t(c,n(c,a)))}if(r&&typeof r=="object"){const a={};for(const[c,l]of Object.entries(r)){if(l==null)continue;const h=Wa(s?.properties?.[c],e);if(h&&"default"in h&&rx(h.default,l)&&!(o&&ix.includes(c)))continue;const d=t(l,h);d&&typeof d=="object"&&!Array.isArray(d)&&Object.keys(d).length===0&&h&&!(s?.required??[]).includes(c)||(a[c]=d)}return a}return r},n=(r,s)=>{const o=s?.oneOf??s?.anyOf;if(!o)return s;const a=r&&typeof r=="object"&&!Array.isArray(r);for(const c of o){const l=Wa(c,e);if(l&&a&&l.properties&&Object.keys(r).every(h=>h in l.properties)&&(l.required??[]).every(h=>h in r))return l}return Wa(o[0],e)};return t(bh(i),e,!0)}function bh(i){if(Array.isArray(i))return i.map(bh);if(i&&typeof i=="object"){const e={};for(const[t,n]of Object.entries(i))n!=null&&(e[t]=bh(n));return e}return i}function On(i){const e=t=>{if(Array.isArray(t))return t.map(e);if(t&&typeof t=="object"){const n={};for(const r of Object.keys(t).sort()){const s=t[r];s!==void 0&&(n[r]=e(s))}return n}return t};return JSON.stringify(e(i))}function ai(i){return structuredClone(i)}function ta(i){const e=String(i??""),t=/^keyframes\[(\d+)\](?:\.([A-Za-z_]+)(?:\[(\d+)\])?)?/.exec(e);return t?{index:Number(t[1]),field:t[2]??null,sub:t[3]!==void 0?Number(t[3]):null,path:e}:{index:null,field:e.split(/[.[]/)[0]||null,sub:null,path:e}}function Eh(i,e){const t=i[e];if(tn(t))return!0;const n=e===i.length-1,r=n?null:i[e+1],s=!!r&&(tn(r)||r.interpolation==="ptp");return e===0||n||(t.hold??0)>0||!!t.stop||s||t.interpolation==="ptp"}function sx(i,e){let t=e-1;for(;t>0&&!Eh(i,t);)t--;return Math.max(0,t)}function ox(i){return i.kind==="hold"?"hold":i.kind==="motion"?"motion":i.kind==="ptp"?"ptp":i.timing.startsWith("authored")?"authored":"planned"}function Jc(i,e){const t=Math.hypot(e[0]-i[0],e[1]-i[1],e[2]-i[2]),n=Math.max(Math.abs(e[3]-i[3]),Math.abs(e[4]-i[4]),Math.abs(e[5]-i[5]));return Math.max(.8,t/.4+n/25+.5)}function ax(i,e){const t=i.keyframes,n=[],r=[];let s=0,o=oc(t,0);if(i.transitions?.from_home&&e){const h=Jc(e,o);r.push({start:0,end:h,cls:"ptp",keyframes:[0],segment:null}),s=h}let a=0,c=s;for(let h=0;h<t.length;h++){const d=t[h];if(tn(d)){n.push({index:h,time:s,end:s+d.duration,estimated:!1,timed:!1}),r.push({start:s,end:s+d.duration,cls:"motion",keyframes:[h],segment:null}),s+=d.duration,a=h,c=s;continue}const f=d.t!==void 0&&d.t!==null;if(h>0){const p=s;if(s=f?d.t:s+Jc(o,d.pose),o=d.pose,d.interpolation==="ptp")r.push({start:p,end:s,cls:"ptp",keyframes:[h-1,h],segment:null});else if(Eh(t,h)){const m=lx(a,h),E=m.slice(1).every(g=>{const _=t[g];return!tn(_)&&_.t!==void 0&&_.t!==null});r.push({start:c,end:s,cls:E?"authored":"planned",keyframes:m,segment:null})}}n.push({index:h,time:s,end:s+(d.hold??0),estimated:!f&&h>0,timed:f}),(d.hold??0)>0&&(r.push({start:s,end:s+d.hold,cls:"hold",keyframes:[h],segment:null}),s+=d.hold),Eh(t,h)&&(a=h,c=s)}if(i.transitions?.to_home&&e){const h=Jc(o,e);r.push({start:s,end:s+h,cls:"ptp",keyframes:[t.length-1],segment:null}),s+=h}let l=1/0;for(let h=n.length-1;h>=0;h--){const d=n[h];if(d.timed){l=Math.min(l,d.time);continue}if(d.estimated&&d.end>l){const f=d.end-d.time;d.end=Math.max(0,l-.05),d.time=Math.max(0,d.end-f)}l=Math.min(l,d.time)}return{items:n,segments:r.map(h=>({...h,end:Math.max(h.start,h.end)})),duration:Math.max(s,1)}}function lx(i,e){const t=[];for(let n=i;n<=e;n++)t.push(n);return t}function ep(i,e,t){const n=i.keyframes.length,r=new Array(n).fill(null),s=new Array(n).fill(null),o=(h,d)=>{h>=0&&h<n&&(r[h]===null||d<r[h])&&(r[h]=d)},a=[];let c=0;e.forEach((h,d)=>{const f=h.start_s+h.duration_s;c=Math.max(c,f);const p=ox(h);a.push({start:h.start_s,end:f,cls:p,keyframes:h.keyframes,segment:h.segment});const m=h.keyframes;if(h.kind==="hold"){o(m[0],h.start_s),s[m[0]]=f;return}if(h.kind==="motion"){o(m[0],h.start_s),s[m[0]]=f;return}if(m.length===1){d===0?o(m[0],f):o(m[0],h.start_s);return}o(m[0],h.start_s),o(m[m.length-1],f);const E=m.slice(1,-1);if(E.length){const g=cx(i,m,h.start_s,f);E.forEach((_,M)=>{const S=t?.(_,h.start_s,f);o(_,S??g[M+1])})}});const l=[];for(let h=0;h<n;h++){const d=i.keyframes[h],f=r[h]??0,p=!tn(d)&&d.t!==void 0&&d.t!==null;l.push({index:h,time:f,end:s[h]??f,estimated:!1,timed:p})}return{items:l,segments:a,duration:Math.max(c,.001)}}function cx(i,e,t,n){const r=e.map(a=>i.keyframes[a].pose??[0,0,0,0,0,0]),s=[0];for(let a=1;a<r.length;a++){const c=r[a-1],l=r[a];s.push(s[a-1]+Math.hypot(l[0]-c[0],l[1]-c[1],l[2]-c[2])+.5*(Math.PI/180)*Math.hypot(l[3]-c[3],l[4]-c[4],l[5]-c[5]))}const o=s[s.length-1]||1;return s.map(a=>t+(n-t)*a/o)}const Xa=(i,e)=>Math.ceil(i/e-1e-9)*e,oo=i=>Math.round(i*1e6)/1e6;function Ya(i,e,t){for(let n=e+1;n<i.keyframes.length;n++){const r=i.keyframes[n];!tn(r)&&r.t!==void 0&&r.t!==null&&(r.t=oo(r.t+t))}}function ux(i,e){if(!e||e.keyframe===void 0||e.keyframe===null)return[];const t=[],n=e.keyframe,r=i.keyframes[n];if(!r)return t;const s=e.min_feasible_duration_s??null,o=e.requested_duration_s??null;if(e.kind==="authored timing infeasible"&&s&&o&&s>o){const a=Xa(s*1.005/o,.001);if(tn(r))t.push({label:`Use the minimum (${(o*a).toFixed(2)} s)`,title:`play the motion ${a.toFixed(3)}× slower: duration and ramp ×${a.toFixed(3)}, frequencies ÷${a.toFixed(3)}`,apply:c=>{const l=ai(c),h=l.keyframes[n];return h.duration=oo(h.duration*a),h.ramp=oo((h.ramp??1)*a),h.omega_rad_s=h.omega_rad_s.map(d=>oo(d/a)),Ya(l,n,h.duration-c.keyframes[n].duration),l}});else if(r.t!==void 0&&r.t!==null){const c=Xa(Math.max(0,s-o),.01);t.push({label:`Use the minimum (≈${s.toFixed(2)} s)`,title:`plan segment ${e.segment} (jerk-limited, time-optimal: about ${s.toFixed(3)} s instead of the authored ${o.toFixed(3)} s): its keyframes lose their t; later times shift by ${c.toFixed(2)} s`,apply:l=>{const h=ai(l),d=sx(h.keyframes,n);for(let f=d+1;f<=n;f++){const p=h.keyframes[f];tn(p)||delete p.t}return Ya(h,n,c),h}})}i.planning?.stretch_infeasible||t.push({label:"Stretch",title:"planning.stretch_infeasible: true — play segments that break a limit uniformly slower (by the smallest factor that meets every limit)",apply:c=>{const l=ai(c);return l.planning={...l.planning??{},stretch_infeasible:!0},l}})}else if(e.kind==="ptp infeasible"&&s&&!tn(r)&&r.t!==void 0&&r.t!==null&&o){const a=Xa(s*1.005,.01)-o;t.push({label:`Use the minimum (${(o+a).toFixed(2)} s)`,title:`the PTP move into keyframes[${n}] lasts at least ${s.toFixed(3)} s: t ${r.t} → ${oo(r.t+a)} s; later times shift by the difference`,apply:c=>{const l=ai(c);return l.keyframes[n].t=oo(r.t+a),Ya(l,n,a),l}})}else if(e.kind==="requested time too short"&&!tn(r)&&r.t!==void 0&&r.t!==null&&e.limit){const a=Xa(e.limit,.01);t.push({label:`Use the earliest time (${a.toFixed(2)} s)`,title:`the platform arrives at ${e.limit.toFixed(3)} s at the earliest: t ${r.t} → ${a} s; later times shift by the difference`,apply:c=>{const l=ai(c);return l.keyframes[n].t=a,Ya(l,n,a-r.t),l}})}return t}const hx={format:"vss-ride/1",name:"untitled",rig:"williams2007",output_rate_hz:1e3,keyframes:[{pose:[0,0,1.5,0,0,0]},{pose:[.2,0,1.6,0,5,0],hold:1}]},tp=[{name:"Heave (z sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,.2,0,0,0],omega_rad_s:[0,0,2,0,0,0],ramp:1}},{name:"Roll (γ sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,0,0,8],omega_rad_s:[0,0,0,0,0,2],ramp:1}},{name:"Pitch (β sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,0,8,0],omega_rad_s:[0,0,0,0,2,0],ramp:1}},{name:"Yaw (α sine)",motion:{motion:"sine",duration:8,amplitude:[0,0,0,10,0,0],omega_rad_s:[0,0,0,1.5,0,0],ramp:1}},{name:"Surge (x sine)",motion:{motion:"sine",duration:8,amplitude:[.15,0,0,0,0,0],omega_rad_s:[1.5,0,0,0,0,0],ramp:1}},{name:"Paper §5.3 (z + α)",motion:{motion:"sine",duration:10,amplitude:[0,0,1,30,0,0],omega_rad_s:[0,0,1,2,0,0],ramp:1}}];function oc(i,e){for(let t=Math.min(e,i.length-1);t>=0;t--){const n=i[t];if(!tn(n))return n.pose}return[0,0,1.5,0,0,0]}const fx=i=>i===null?"null":Array.isArray(i)?"array":typeof i=="number"?Number.isInteger(i)?"integer":"number":typeof i;function dx(i,e){const t=fx(i);return e==="number"?t==="number"||t==="integer":t===e}const zo=(i,e)=>typeof e=="number"?`${i}[${e}]`:i?`${i}.${e}`:e;class px{constructor(e){this.root=e}root;resolve(e){let t=0;for(;e.$ref&&t++<20;){const n=e.$ref.replace(/^#\/\$defs\//,""),r=this.root.$defs?.[n];if(!r)break;e={...r,...Object.fromEntries(Object.entries(e).filter(([s])=>s!=="$ref"))}}return e}schemaAt(e,t){let n=this.root,r=t;for(const s of e){if(!n||(n=this.resolve(n),(n.oneOf||n.anyOf)&&(n=this.pick(n.oneOf??n.anyOf,r)),!n))return;n=this.resolve(n),typeof s=="number"?n=n.items:n=n.properties?.[s],r=r&&typeof r=="object"?r[s]:void 0}return n&&(n=this.resolve(n)),n}pick(e,t){let n,r=1/0;for(const s of e){const o=this.errors(t,s,"").length;if(o===0)return s;const a=this.resolve(s),c=a.properties&&Object.entries(a.properties).find(([,h])=>"const"in this.resolve(h)),l=c&&t&&typeof t=="object"&&t[c[0]]===this.resolve(c[1]).const?-1e3:0;o+l<r&&(n=s,r=o+l)}return n}validate(e){return this.errors(e,this.root,"")}errors(e,t,n){const r=this.resolve(t),s=[],o=(a,c=n)=>s.push({loc:c,msg:a});if(r.anyOf||r.oneOf){const a=r.anyOf??r.oneOf,c=a.filter(l=>this.errors(e,l,n).length===0).length;if(c===0)return this.errors(e,this.pick(a,e)??a[0],n);r.oneOf&&c>1&&o("matches more than one variant")}if(r.const!==void 0&&e!==r.const&&o(`must be ${JSON.stringify(r.const)}`),r.enum&&!r.enum.some(a=>a===e)&&o(`must be one of ${r.enum.map(a=>JSON.stringify(a)).join(", ")}`),r.type){const a=Array.isArray(r.type)?r.type:[r.type];if(!a.some(c=>dx(e,c)))return o(`must be ${a.map(c=>c==="array"?"a list":c==="object"?"an object":c==="integer"?"an integer":`a ${c}`).join(" or ")}`),s}if(typeof e=="number"&&(Number.isFinite(e)||o("must be a finite number"),r.minimum!==void 0&&e<r.minimum&&o(`must be ≥ ${r.minimum}`),r.maximum!==void 0&&e>r.maximum&&o(`must be ≤ ${r.maximum}`),r.exclusiveMinimum!==void 0&&e<=r.exclusiveMinimum&&o(`must be > ${r.exclusiveMinimum}`),r.exclusiveMaximum!==void 0&&e>=r.exclusiveMaximum&&o(`must be < ${r.exclusiveMaximum}`)),typeof e=="string"&&(r.minLength!==void 0&&e.length<r.minLength&&o(r.minLength===1?"must not be empty":`at least ${r.minLength} characters`),r.maxLength!==void 0&&e.length>r.maxLength&&o(`at most ${r.maxLength} characters`)),Array.isArray(e)&&(r.minItems!==void 0&&e.length<r.minItems&&o(`needs at least ${r.minItems} items, has ${e.length}`),r.maxItems!==void 0&&e.length>r.maxItems&&o(`takes at most ${r.maxItems} items, has ${e.length}`),r.items&&e.forEach((a,c)=>s.push(...this.errors(a,r.items,zo(n,c))))),e&&typeof e=="object"&&!Array.isArray(e)){const a=e;for(const c of r.required??[])(!(c in a)||a[c]===void 0)&&o("is required",zo(n,c));for(const[c,l]of Object.entries(a)){if(l===void 0)continue;const h=r.properties?.[c];h?s.push(...this.errors(l,h,zo(n,c))):r.additionalProperties===!1?o("is not a known field",zo(n,c)):r.additionalProperties&&typeof r.additionalProperties=="object"&&s.push(...this.errors(l,r.additionalProperties,zo(n,c)))}}return s}}class wc{ls=new Set;version=0;subscribe(e){return this.ls.add(e),()=>this.ls.delete(e)}emit(){this.version++;for(const e of[...this.ls])e()}}const Hs={key:i=>`vss.draft.${i}`,get(i){try{const e=localStorage.getItem(this.key(i));return e?JSON.parse(e):null}catch{return null}},put(i,e){try{localStorage.setItem(this.key(i),JSON.stringify(e))}catch{}},drop(i){try{localStorage.removeItem(this.key(i))}catch{}}},qa={phase:"idle",job:null,progress:0,stage:"",message:"",report:null,fixes:[],summary:null,doc:null,startedAt:0};class mx extends wc{constructor(e,t,n){super(),this.api=e,this.id=t,this.schema=n,this.validator=n?new px(n):null,this.doc={name:"",keyframes:[]},this.saved=this.doc}api;id;schema;doc;saved;etag="";revision=0;history=new tx;selected=null;serverErrors=[];banner=null;conflict=null;draft=null;saving=!1;compileState={...qa};track=null;trackLoading=null;rig=null;rigError="";validator;draftTimer=null;worker=null;abort=null;clientErrorsCache={v:-1,errs:[]};async load(){const e=await this.api.getRide(this.id);this.adopt(e.data,e.etag??"");const t=Hs.get(this.id);this.draft=t&&On(t.doc)!==On(this.saved)?t:null,this.emit(),await this.loadRig(),await this.loadLastTrack()}adopt(e,t){this.etag=t,this.revision=Number(e.revision??0),this.saved=Qd(sc(e),this.schema??void 0),this.doc=ai(this.saved),this.conflict=null}async loadRig(){const e=this.doc.rig??"williams2007";if(!(this.rig&&(this.rig.doc.name===e||this.rig.doc.id===e))){try{let t;try{t=await this.api.getRig(e)}catch(n){if(!(n instanceof Li)||n.status!==404)throw n;const s=(await this.api.listRigs()).data.find(o=>o.name===e||o.id===e);if(!s)throw n;t=await this.api.getRig(s.id)}this.rig=new Mh(t.data),this.rigError=""}catch(t){this.rigError=`rig ${e}: ${t.message}`}this.emit()}}async loadLastTrack(){try{const t=[...(await this.api.jobs(`ride_id=${encodeURIComponent(this.id)}&kind=compile&limit=500`)).data].reverse().find(n=>n.state==="succeeded"&&n.revision===this.revision&&n.track_url);t&&!this.track&&this.compileState.phase==="idle"&&(this.compileState={...qa,phase:"verified",job:t,progress:1,stage:"done",summary:t.report,doc:ai(this.saved),startedAt:performance.now()},this.emit(),this.loadTrack(t))}catch{}}get dirty(){return On(this.doc)!==On(this.saved)}get clientErrors(){return this.clientErrorsCache.v!==this.version&&(this.clientErrorsCache={v:this.version,errs:this.validator?this.validator.validate(this.doc):[]}),this.clientErrorsCache.errs}errorsAt(e){return[...this.clientErrors,...this.serverErrors].filter(n=>ta(n.loc).index===e)}edit(e,t=null){const n=this.doc,r=ai(n),s=e(r)??r;On(s)!==On(n)&&(this.history.push(n,t),this.doc=s,this.afterEdit(n))}replaceDoc(e,t=null){this.edit(()=>ai(e),t)}afterEdit(e){const t=e?.keyframes,n=this.doc.keyframes;this.serverErrors=!t||t.length!==n.length?[]:this.serverErrors.filter(r=>{const s=ta(r.loc).index;return s!==null&&On(t[s])===On(n[s])}),this.selected!==null&&this.selected>=this.doc.keyframes.length&&(this.selected=this.doc.keyframes.length?this.doc.keyframes.length-1:null),this.scheduleDraft(),(this.doc.rig??"williams2007")!==(this.rig?.doc.name??"")&&this.loadRig(),this.emit()}undo(){const e=this.history.undo(this.doc);if(e){const t=this.doc;this.doc=e,this.afterEdit(t)}}redo(){const e=this.history.redo(this.doc);if(e){const t=this.doc;this.doc=e,this.afterEdit(t)}}select(e){e!==null&&(e<0||e>=this.doc.keyframes.length)||this.selected!==e&&(this.selected=e,this.history.seal(),this.emit())}scheduleDraft(){this.draftTimer&&clearTimeout(this.draftTimer),this.draftTimer=setTimeout(()=>{this.dirty?Hs.put(this.id,{doc:this.doc,baseRevision:this.revision,savedAt:Date.now()}):Hs.drop(this.id)},300)}restoreDraft(){if(!this.draft)return;const e=this.draft;this.draft=null,this.replaceDoc(e.doc)}discardDraft(){Hs.drop(this.id),this.draft=null,this.emit()}async save(){if(this.saving)return!1;const e=this.clientErrors;if(e.length)return this.banner={kind:"error",text:`Fix ${e.length} error${e.length>1?"s":""} before saving: ${e[0].loc}: ${e[0].msg}`},this.emit(),!1;if(!this.dirty)return!0;this.saving=!0,this.banner=null,this.emit();try{const t=await this.api.updateRide(this.id,this.doc,this.etag),n=this.doc;return this.etag=t.etag??this.etag,this.revision=Number(t.data.revision??this.revision+1),this.saved=Qd(sc(t.data),this.schema??void 0),On(n)===On(this.doc)&&(this.doc=ai(this.saved)),this.serverErrors=[],this.conflict=null,Hs.drop(this.id),this.draft=null,!0}catch(t){return this.handleError(t,"Save failed"),!1}finally{this.saving=!1,this.emit()}}handleError(e,t){if(e instanceof Li)if(e.status===412||e.status===428){const n=e.problem.current_revision;this.conflict={message:e.status===412?`This ride was changed elsewhere${typeof n=="number"?` (now at revision ${n}; you edited revision ${this.revision})`:""}. ${e.detail}`:`${e.title}: ${e.detail}`,currentRevision:typeof n=="number"?n:null}}else{this.serverErrors=e.errors,this.banner={kind:"error",text:`${t}: ${e.detail}`};const n=e.errors.map(r=>ta(r.loc).index).find(r=>r!==null);n!=null&&(this.selected=n)}else this.banner={kind:"error",text:`${t}: ${e.message}`}}async reload(){const e=await this.api.getRide(this.id);this.adopt(e.data,e.etag??""),this.history.clear(),Hs.drop(this.id),this.draft=null,this.serverErrors=[],this.banner={kind:"info",text:`Reloaded revision ${this.revision}.`},this.emit()}async compile(){if(["saving","queued","running"].includes(this.compileState.phase))return;this.abort?.abort();const e=this.abort=new AbortController;if(this.compileState={...qa,phase:"saving",stage:"saving",startedAt:performance.now()},this.emit(),(this.dirty||this.clientErrors.length)&&!await this.save()){this.compileState={...qa,phase:"error",message:this.banner?.text??this.conflict?.message??"save failed"},this.emit();return}const t=ai(this.saved);try{const r=(await this.api.compile(this.id)).data;this.compileState={...this.compileState,phase:"queued",job:r,stage:r.stage,progress:r.progress,doc:t},this.emit();const s=await this.api.waitJob(r.id,o=>{this.compileState={...this.compileState,job:o,phase:o.state==="running"?"running":this.compileState.phase,progress:o.progress,stage:o.stage},this.emit()},e.signal);if(s.state==="succeeded")this.compileState={...this.compileState,phase:"verified",job:s,progress:1,stage:"done",summary:s.report},this.serverErrors=[],this.emit(),this.loadTrack(s);else if(s.state==="failed"){const o=s.error??{},a=o.report??null,l=[...Array.isArray(o.errors)?o.errors:[]];if(a&&typeof a.keyframe=="number"){const d=/wrench-feasible|tension margin/.test(String(a.kind??a.constraint??""))?"pose":gx(t,a.keyframe);l.push({loc:`keyframes[${a.keyframe}]${d?"."+d:""}`,msg:o.message??"infeasible"})}this.serverErrors=l;const h=l.map(d=>ta(d.loc).index).find(d=>d!==null);h!=null&&(this.selected=h),this.compileState={...this.compileState,phase:"failed",job:s,message:o.message??"the compile failed",report:a,fixes:ux(this.doc,a)},this.emit()}else this.compileState={...this.compileState,phase:"cancelled",job:s,message:"cancelled"},this.emit()}catch(n){if(n.name==="AbortError")return;this.handleError(n,"Compile failed"),this.compileState={...this.compileState,phase:"error",message:n instanceof Li?`${n.title}: ${n.detail}`:n.message},this.emit()}}async cancelCompile(){const e=this.compileState.job;if(e)try{await this.api.cancelJob(e.id)}catch{}}applyFix(e){this.replaceDoc(e.apply(this.doc)),this.compileState={...this.compileState,fixes:[]},this.banner={kind:"info",text:`Applied: ${e.title}. Compile again to check.`},this.emit()}loadTrack(e){if(!e.track_url)return;this.worker?.terminate();const t=this.worker=new Worker(new URL("/assets/trackWorker-BEUtc521.js",import.meta.url),{type:"module"}),n=performance.now();this.trackLoading={stage:"download",fraction:0},this.emit(),t.onmessage=r=>{const s=r.data;if(s.type==="progress"){this.trackLoading={stage:s.stage,fraction:s.fraction},this.emit();return}if(t.terminate(),this.worker===t&&(this.worker=null),this.trackLoading=null,s.type==="error"){this.banner={kind:"error",text:`Track: ${s.message}`},this.emit();return}this.track&&(URL.revokeObjectURL(this.track.url),URL.revokeObjectURL(this.track.reportUrl));const o=JSON.parse(s.track.meta.rig??"{}"),a=`${e.report?.ride??this.doc.name??"track"}-r${e.revision??""}`,c=s.track.attachments["verification.json"]??JSON.stringify(e.report??{},null,1);this.track={track:s.track,riderG:s.riderG,msdvT:s.msdvT,msdv:s.msdv,sha256:s.sha256,etag:s.etag,url:URL.createObjectURL(s.blob),reportUrl:URL.createObjectURL(new Blob([c],{type:"application/json"})),fileName:a.replace(/[^\w.-]+/g,"_"),bytes:s.bytes,rig:new Mh(o),limits:JSON.parse(s.track.meta.limits??"{}"),jobId:e.id,revision:e.revision,timings:{...s.timings,ready_ms:performance.now()-n}},this.emit()},t.onerror=r=>{this.trackLoading=null,this.banner={kind:"error",text:`Track worker: ${r.message}`},this.emit()},t.postMessage({url:e.track_url,key:this.api.key})}get plannedSegments(){const e=this.compileState;return e.phase!=="verified"||!e.summary||!e.doc||On(e.doc.keyframes)!==On(this.doc.keyframes)||On(e.doc.transitions??{})!==On(this.doc.transitions??{})?null:e.summary.segments??null}dispose(){this.abort?.abort(),this.worker?.terminate(),this.track&&(URL.revokeObjectURL(this.track.url),URL.revokeObjectURL(this.track.reportUrl))}}function gx(i,e){const t=i.keyframes[e];return t?tn(t)?"duration":t.t!==void 0&&t.t!==null?"t":"":""}class _x extends wc{time=0;duration=0;playing=!1;speed=1;raf=0;last=0;tickers=new Set;frames=0;onTick(e){return this.tickers.add(e),()=>this.tickers.delete(e)}tick=e=>{const t=Math.min(.1,(e-this.last)/1e3);this.last=e;let n=this.time+t*this.speed;n>=this.duration&&(n=this.duration,this.playing=!1),this.time=n,this.frames++;for(const r of this.tickers)r(n);this.playing?this.raf=requestAnimationFrame(this.tick):this.emit()};play(){this.playing||this.duration<=0||(this.time>=this.duration-1e-9&&(this.time=0),this.playing=!0,this.last=performance.now(),this.raf=requestAnimationFrame(this.tick),this.emit())}pause(){this.playing&&(this.playing=!1,cancelAnimationFrame(this.raf),this.emit())}toggle(){this.playing?this.pause():this.play()}seek(e){this.time=Math.max(0,Math.min(this.duration,e));for(const t of this.tickers)t(this.time);this.emit()}setDuration(e){this.duration=e,this.time>e&&(this.time=e),this.emit()}}const wh=(i,e,t)=>`${i}|${e.map(n=>n.toFixed(5)).join(",")}|${t}`;class m0 extends wc{constructor(e){super(),this.api=e}api;result=null;error="";pending=!1;want=null;busy=!1;cache=new Map;request(e,t,n){if(!t){this.want=null,this.result=null,this.emit();return}const r=this.cache.get(wh(e,t,n));if(r){this.want=null,this.result=r,this.pending=!1,this.emit();return}this.want={rig:e,pose:[...t],margin:n},this.pending=!0,this.emit(),this.pump()}async pump(){if(!this.busy){this.busy=!0;try{for(;this.want;){const e=this.want;this.want=null;const t=performance.now();try{const n={rig:e.rig,pose:e.pose},[r,s,o]=await Promise.all([this.api.analysis("ik",n),this.api.analysis("tensions",{...n,method:"qp"}),this.api.analysis("feasibility",{...n,margin_N:e.margin})]),a={pose:e.pose,lengths:r.data.lengths_m,tensions:s.data.tensions_N,margin:o.data.tension_margin_N,required:e.margin,feasible:o.data.feasible&&o.data.tension_margin_N>=e.margin&&o.data.lengths_in_range!==!1,lengthsInRange:o.data.lengths_in_range!==!1,ms:performance.now()-t};this.cache.set(wh(e.rig,e.pose,e.margin),a),this.cache.size>2e3&&this.cache.clear(),this.want||(this.result=a,this.error="")}catch(n){this.error=n.message}}}finally{this.busy=!1,this.pending=!1,this.emit()}}}}class vx extends wc{constructor(e,t=3){super(),this.api=e,this.concurrency=t}api;concurrency;map=new Map;queue=[];active=0;get(e,t,n){const r=wh(e,t,n),s=this.map.get(r);return s===void 0&&t.every(Number.isFinite)&&(this.map.set(r,"pending"),this.queue.push({key:r,rig:e,pose:[...t],margin:n}),queueMicrotask(()=>this.pump())),s??"pending"}pump(){for(;this.active<this.concurrency&&this.queue.length;){const e=this.queue.shift();this.active++,this.api.analysis("feasibility",{rig:e.rig,pose:e.pose,margin_N:e.margin}).then(t=>this.map.set(e.key,{feasible:t.data.feasible&&t.data.tension_margin_N>=e.margin&&t.data.lengths_in_range!==!1,margin:t.data.tension_margin_N})).catch(()=>this.map.set(e.key,{feasible:!1,margin:NaN})).finally(()=>{this.active--,this.emit(),this.pump()})}}}function xx(i){return i&&i.__esModule&&Object.prototype.hasOwnProperty.call(i,"default")?i.default:i}var Xn={},$a={},Br={},np;function Na(){if(np)return Br;np=1;function i(o){return typeof o>"u"||o===null}function e(o){return typeof o=="object"&&o!==null}function t(o){return Array.isArray(o)?o:i(o)?[]:[o]}function n(o,a){if(a){const c=Object.keys(a);for(let l=0,h=c.length;l<h;l+=1){const d=c[l];o[d]=a[d]}}return o}function r(o,a){let c="";for(let l=0;l<a;l+=1)c+=o;return c}function s(o){return o===0&&Number.NEGATIVE_INFINITY===1/o}return Br.isNothing=i,Br.isObject=e,Br.toArray=t,Br.repeat=r,Br.isNegativeZero=s,Br.extend=n,Br}var jc,ip;function Ua(){if(ip)return jc;ip=1;function i(t,n){let r="";const s=t.reason||"(unknown reason)";return t.mark?(t.mark.name&&(r+='in "'+t.mark.name+'" '),r+="("+(t.mark.line+1)+":"+(t.mark.column+1)+")",!n&&t.mark.snippet&&(r+=`

`+t.mark.snippet),s+" "+r):s}function e(t,n){Error.call(this),this.name="YAMLException",this.reason=t,this.mark=n,this.message=i(this,!1),Error.captureStackTrace?Error.captureStackTrace(this,this.constructor):this.stack=new Error().stack||""}return e.prototype=Object.create(Error.prototype),e.prototype.constructor=e,e.prototype.toString=function(n){return this.name+": "+i(this,n)},jc=e,jc}var Qc,rp;function yx(){if(rp)return Qc;rp=1;const i=Na();function e(r,s,o,a,c){let l="",h="";const d=Math.floor(c/2)-1;return a-s>d&&(l=" ... ",s=a-d+l.length),o-a>d&&(h=" ...",o=a+d-h.length),{str:l+r.slice(s,o).replace(/\t/g,"→")+h,pos:a-s+l.length}}function t(r,s){return i.repeat(" ",s-r.length)+r}function n(r,s){if(s=Object.create(s||null),!r.buffer)return null;s.maxLength||(s.maxLength=79),typeof s.indent!="number"&&(s.indent=1),typeof s.linesBefore!="number"&&(s.linesBefore=3),typeof s.linesAfter!="number"&&(s.linesAfter=2);const o=/\r?\n|\r|\0/g,a=[0],c=[];let l,h=-1;for(;l=o.exec(r.buffer);)c.push(l.index),a.push(l.index+l[0].length),r.position<=l.index&&h<0&&(h=a.length-2);h<0&&(h=a.length-1);let d="";const f=Math.min(r.line+s.linesAfter,c.length).toString().length,p=s.maxLength-(s.indent+f+3);for(let E=1;E<=s.linesBefore&&!(h-E<0);E++){const g=e(r.buffer,a[h-E],c[h-E],r.position-(a[h]-a[h-E]),p);d=i.repeat(" ",s.indent)+t((r.line-E+1).toString(),f)+" | "+g.str+`
`+d}const m=e(r.buffer,a[h],c[h],r.position,p);d+=i.repeat(" ",s.indent)+t((r.line+1).toString(),f)+" | "+m.str+`
`,d+=i.repeat("-",s.indent+f+3+m.pos)+`^
`;for(let E=1;E<=s.linesAfter&&!(h+E>=c.length);E++){const g=e(r.buffer,a[h+E],c[h+E],r.position-(a[h]-a[h+E]),p);d+=i.repeat(" ",s.indent)+t((r.line+E+1).toString(),f)+" | "+g.str+`
`}return d.replace(/\n$/,"")}return Qc=n,Qc}var eu,sp;function ri(){if(sp)return eu;sp=1;const i=Ua(),e=["kind","multi","resolve","construct","instanceOf","predicate","represent","representName","defaultStyle","styleAliases"],t=["scalar","sequence","mapping"];function n(s){const o={};return s!==null&&Object.keys(s).forEach(function(a){s[a].forEach(function(c){o[String(c)]=a})}),o}function r(s,o){if(o=o||{},Object.keys(o).forEach(function(a){if(e.indexOf(a)===-1)throw new i('Unknown option "'+a+'" is met in definition of "'+s+'" YAML type.')}),this.options=o,this.tag=s,this.kind=o.kind||null,this.resolve=o.resolve||function(){return!0},this.construct=o.construct||function(a){return a},this.instanceOf=o.instanceOf||null,this.predicate=o.predicate||null,this.represent=o.represent||null,this.representName=o.representName||null,this.defaultStyle=o.defaultStyle||null,this.multi=o.multi||!1,this.styleAliases=n(o.styleAliases||null),t.indexOf(this.kind)===-1)throw new i('Unknown kind "'+this.kind+'" is specified for "'+s+'" YAML type.')}return eu=r,eu}var tu,op;function g0(){if(op)return tu;op=1;const i=Ua(),e=ri();function t(s,o){const a=[];return s[o].forEach(function(c){let l=a.length;a.forEach(function(h,d){h.tag===c.tag&&h.kind===c.kind&&h.multi===c.multi&&(l=d)}),a[l]=c}),a}function n(){const s={scalar:{},sequence:{},mapping:{},fallback:{},multi:{scalar:[],sequence:[],mapping:[],fallback:[]}};function o(a){a.multi?(s.multi[a.kind].push(a),s.multi.fallback.push(a)):s[a.kind][a.tag]=s.fallback[a.tag]=a}for(let a=0,c=arguments.length;a<c;a+=1)arguments[a].forEach(o);return s}function r(s){return this.extend(s)}return r.prototype.extend=function(o){let a=[],c=[];if(o instanceof e)c.push(o);else if(Array.isArray(o))c=c.concat(o);else if(o&&(Array.isArray(o.implicit)||Array.isArray(o.explicit)))o.implicit&&(a=a.concat(o.implicit)),o.explicit&&(c=c.concat(o.explicit));else throw new i("Schema.extend argument should be a Type, [ Type ], or a schema definition ({ implicit: [...], explicit: [...] })");a.forEach(function(h){if(!(h instanceof e))throw new i("Specified list of YAML types (or a single Type object) contains a non-Type object.");if(h.loadKind&&h.loadKind!=="scalar")throw new i("There is a non-scalar type in the implicit list of a schema. Implicit resolving of such types is not supported.");if(h.multi)throw new i("There is a multi type in the implicit list of a schema. Multi tags can only be listed as explicit.")}),c.forEach(function(h){if(!(h instanceof e))throw new i("Specified list of YAML types (or a single Type object) contains a non-Type object.")});const l=Object.create(r.prototype);return l.implicit=(this.implicit||[]).concat(a),l.explicit=(this.explicit||[]).concat(c),l.compiledImplicit=t(l,"implicit"),l.compiledExplicit=t(l,"explicit"),l.compiledTypeMap=n(l.compiledImplicit,l.compiledExplicit),l},tu=r,tu}var nu,ap;function _0(){if(ap)return nu;ap=1;const i=ri();return nu=new i("tag:yaml.org,2002:str",{kind:"scalar",construct:function(e){return e!==null?e:""}}),nu}var iu,lp;function v0(){if(lp)return iu;lp=1;const i=ri();return iu=new i("tag:yaml.org,2002:seq",{kind:"sequence",construct:function(e){return e!==null?e:[]}}),iu}var ru,cp;function x0(){if(cp)return ru;cp=1;const i=ri();return ru=new i("tag:yaml.org,2002:map",{kind:"mapping",construct:function(e){return e!==null?e:{}}}),ru}var su,up;function y0(){if(up)return su;up=1;const i=g0();return su=new i({explicit:[_0(),v0(),x0()]}),su}var ou,hp;function S0(){if(hp)return ou;hp=1;const i=ri();function e(r){if(r===null)return!0;const s=r.length;return s===1&&r==="~"||s===4&&(r==="null"||r==="Null"||r==="NULL")}function t(){return null}function n(r){return r===null}return ou=new i("tag:yaml.org,2002:null",{kind:"scalar",resolve:e,construct:t,predicate:n,represent:{canonical:function(){return"~"},lowercase:function(){return"null"},uppercase:function(){return"NULL"},camelcase:function(){return"Null"},empty:function(){return""}},defaultStyle:"lowercase"}),ou}var au,fp;function M0(){if(fp)return au;fp=1;const i=ri();function e(r){if(r===null)return!1;const s=r.length;return s===4&&(r==="true"||r==="True"||r==="TRUE")||s===5&&(r==="false"||r==="False"||r==="FALSE")}function t(r){return r==="true"||r==="True"||r==="TRUE"}function n(r){return Object.prototype.toString.call(r)==="[object Boolean]"}return au=new i("tag:yaml.org,2002:bool",{kind:"scalar",resolve:e,construct:t,predicate:n,represent:{lowercase:function(r){return r?"true":"false"},uppercase:function(r){return r?"TRUE":"FALSE"},camelcase:function(r){return r?"True":"False"}},defaultStyle:"lowercase"}),au}var lu,dp;function b0(){if(dp)return lu;dp=1;const i=Na(),e=ri();function t(l){return l>=48&&l<=57||l>=65&&l<=70||l>=97&&l<=102}function n(l){return l>=48&&l<=55}function r(l){return l>=48&&l<=57}function s(l){if(l===null)return!1;const h=l.length;let d=0,f=!1;if(!h)return!1;let p=l[d];if((p==="-"||p==="+")&&(p=l[++d]),p==="0"){if(d+1===h)return!0;if(p=l[++d],p==="b"){for(d++;d<h;d++){if(p=l[d],p!=="0"&&p!=="1")return!1;f=!0}return f&&isFinite(o(l))}if(p==="x"){for(d++;d<h;d++){if(!t(l.charCodeAt(d)))return!1;f=!0}return f&&isFinite(o(l))}if(p==="o"){for(d++;d<h;d++){if(!n(l.charCodeAt(d)))return!1;f=!0}return f&&isFinite(o(l))}}for(;d<h;d++){if(!r(l.charCodeAt(d)))return!1;f=!0}return f?isFinite(o(l)):!1}function o(l){let h=l,d=1,f=h[0];if((f==="-"||f==="+")&&(f==="-"&&(d=-1),h=h.slice(1),f=h[0]),h==="0")return 0;if(f==="0"){if(h[1]==="b")return d*parseInt(h.slice(2),2);if(h[1]==="x")return d*parseInt(h.slice(2),16);if(h[1]==="o")return d*parseInt(h.slice(2),8)}return d*parseInt(h,10)}function a(l){return o(l)}function c(l){return Object.prototype.toString.call(l)==="[object Number]"&&l%1===0&&!i.isNegativeZero(l)}return lu=new e("tag:yaml.org,2002:int",{kind:"scalar",resolve:s,construct:a,predicate:c,represent:{binary:function(l){return l>=0?"0b"+l.toString(2):"-0b"+l.toString(2).slice(1)},octal:function(l){return l>=0?"0o"+l.toString(8):"-0o"+l.toString(8).slice(1)},decimal:function(l){return l.toString(10)},hexadecimal:function(l){return l>=0?"0x"+l.toString(16).toUpperCase():"-0x"+l.toString(16).toUpperCase().slice(1)}},defaultStyle:"decimal",styleAliases:{binary:[2,"bin"],octal:[8,"oct"],decimal:[10,"dec"],hexadecimal:[16,"hex"]}}),lu}var cu,pp;function E0(){if(pp)return cu;pp=1;const i=Na(),e=ri(),t=new RegExp("^(?:[-+]?(?:[0-9]+)(?:\\.[0-9]*)?(?:[eE][-+]?[0-9]+)?|\\.[0-9]+(?:[eE][-+]?[0-9]+)?|[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN))$"),n=new RegExp("^(?:[-+]?\\.(?:inf|Inf|INF)|\\.(?:nan|NaN|NAN))$");function r(l){return l===null||!t.test(l)?!1:isFinite(parseFloat(l,10))?!0:n.test(l)}function s(l){let h=l.toLowerCase();const d=h[0]==="-"?-1:1;return"+-".indexOf(h[0])>=0&&(h=h.slice(1)),h===".inf"?d===1?Number.POSITIVE_INFINITY:Number.NEGATIVE_INFINITY:h===".nan"?NaN:d*parseFloat(h,10)}const o=/^[-+]?[0-9]+e/;function a(l,h){if(isNaN(l))switch(h){case"lowercase":return".nan";case"uppercase":return".NAN";case"camelcase":return".NaN"}else if(Number.POSITIVE_INFINITY===l)switch(h){case"lowercase":return".inf";case"uppercase":return".INF";case"camelcase":return".Inf"}else if(Number.NEGATIVE_INFINITY===l)switch(h){case"lowercase":return"-.inf";case"uppercase":return"-.INF";case"camelcase":return"-.Inf"}else if(i.isNegativeZero(l))return"-0.0";const d=l.toString(10);return o.test(d)?d.replace("e",".e"):d}function c(l){return Object.prototype.toString.call(l)==="[object Number]"&&(l%1!==0||i.isNegativeZero(l))}return cu=new e("tag:yaml.org,2002:float",{kind:"scalar",resolve:r,construct:s,predicate:c,represent:a,defaultStyle:"lowercase"}),cu}var uu,mp;function w0(){return mp||(mp=1,uu=y0().extend({implicit:[S0(),M0(),b0(),E0()]})),uu}var hu,gp;function A0(){return gp||(gp=1,hu=w0()),hu}var fu,_p;function T0(){if(_p)return fu;_p=1;const i=ri(),e=new RegExp("^([0-9][0-9][0-9][0-9])-([0-9][0-9])-([0-9][0-9])$"),t=new RegExp("^([0-9][0-9][0-9][0-9])-([0-9][0-9]?)-([0-9][0-9]?)(?:[Tt]|[ \\t]+)([0-9][0-9]?):([0-9][0-9]):([0-9][0-9])(?:\\.([0-9]*))?(?:[ \\t]*(Z|([-+])([0-9][0-9]?)(?::([0-9][0-9]))?))?$");function n(o){return o===null?!1:e.exec(o)!==null||t.exec(o)!==null}function r(o){let a=0,c=null,l=e.exec(o);if(l===null&&(l=t.exec(o)),l===null)throw new Error("Date resolve error");const h=+l[1],d=+l[2]-1,f=+l[3];if(!l[4])return new Date(Date.UTC(h,d,f));const p=+l[4],m=+l[5],E=+l[6];if(l[7]){for(a=l[7].slice(0,3);a.length<3;)a+="0";a=+a}if(l[9]){const _=+l[10],M=+(l[11]||0);c=(_*60+M)*6e4,l[9]==="-"&&(c=-c)}const g=new Date(Date.UTC(h,d,f,p,m,E,a));return c&&g.setTime(g.getTime()-c),g}function s(o){return o.toISOString()}return fu=new i("tag:yaml.org,2002:timestamp",{kind:"scalar",resolve:n,construct:r,instanceOf:Date,represent:s}),fu}var du,vp;function R0(){if(vp)return du;vp=1;const i=ri();function e(t){return t==="<<"||t===null}return du=new i("tag:yaml.org,2002:merge",{kind:"scalar",resolve:e}),du}var pu,xp;function C0(){if(xp)return pu;xp=1;const i=ri(),e=`ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/=
\r`;function t(o){if(o===null)return!1;let a=0;const c=o.length,l=e;for(let h=0;h<c;h++){const d=l.indexOf(o.charAt(h));if(!(d>64)){if(d<0)return!1;a+=6}}return a%8===0}function n(o){const a=o.replace(/[\r\n=]/g,""),c=a.length,l=e;let h=0;const d=[];for(let p=0;p<c;p++)p%4===0&&p&&(d.push(h>>16&255),d.push(h>>8&255),d.push(h&255)),h=h<<6|l.indexOf(a.charAt(p));const f=c%4*6;return f===0?(d.push(h>>16&255),d.push(h>>8&255),d.push(h&255)):f===18?(d.push(h>>10&255),d.push(h>>2&255)):f===12&&d.push(h>>4&255),new Uint8Array(d)}function r(o){let a="",c=0;const l=o.length,h=e;for(let f=0;f<l;f++)f%3===0&&f&&(a+=h[c>>18&63],a+=h[c>>12&63],a+=h[c>>6&63],a+=h[c&63]),c=(c<<8)+o[f];const d=l%3;return d===0?(a+=h[c>>18&63],a+=h[c>>12&63],a+=h[c>>6&63],a+=h[c&63]):d===2?(a+=h[c>>10&63],a+=h[c>>4&63],a+=h[c<<2&63],a+=h[64]):d===1&&(a+=h[c>>2&63],a+=h[c<<4&63],a+=h[64],a+=h[64]),a}function s(o){return Object.prototype.toString.call(o)==="[object Uint8Array]"}return pu=new i("tag:yaml.org,2002:binary",{kind:"scalar",resolve:t,construct:n,predicate:s,represent:r}),pu}var mu,yp;function P0(){if(yp)return mu;yp=1;const i=ri(),e=Object.prototype.hasOwnProperty,t=Object.prototype.toString;function n(s){if(s===null)return!0;const o={},a=s;for(let c=0,l=a.length;c<l;c+=1){const h=a[c];let d=!1;if(t.call(h)!=="[object Object]")return!1;let f;for(f in h)if(e.call(h,f))if(!d)d=!0;else return!1;if(!d||e.call(o,f))return!1;Object.defineProperty(o,f,{value:!0})}return!0}function r(s){return s!==null?s:[]}return mu=new i("tag:yaml.org,2002:omap",{kind:"sequence",resolve:n,construct:r}),mu}var gu,Sp;function L0(){if(Sp)return gu;Sp=1;const i=ri(),e=Object.prototype.toString;function t(r){if(r===null)return!0;const s=r,o=new Array(s.length);for(let a=0,c=s.length;a<c;a+=1){const l=s[a];if(e.call(l)!=="[object Object]")return!1;const h=Object.keys(l);if(h.length!==1)return!1;o[a]=[h[0],l[h[0]]]}return!0}function n(r){if(r===null)return[];const s=r,o=new Array(s.length);for(let a=0,c=s.length;a<c;a+=1){const l=s[a],h=Object.keys(l);o[a]=[h[0],l[h[0]]]}return o}return gu=new i("tag:yaml.org,2002:pairs",{kind:"sequence",resolve:t,construct:n}),gu}var _u,Mp;function D0(){if(Mp)return _u;Mp=1;const i=ri(),e=Object.prototype.hasOwnProperty;function t(r){if(r===null)return!0;const s=r;for(const o in s)if(e.call(s,o)&&s[o]!==null)return!1;return!0}function n(r){return r!==null?r:{}}return _u=new i("tag:yaml.org,2002:set",{kind:"mapping",resolve:t,construct:n}),_u}var vu,bp;function Ff(){return bp||(bp=1,vu=A0().extend({implicit:[T0(),R0()],explicit:[C0(),P0(),L0(),D0()]})),vu}var Ep;function Sx(){if(Ep)return $a;Ep=1;const i=Na(),e=Ua(),t=yx(),n=Ff(),r=Object.prototype.hasOwnProperty,s=1,o=2,a=3,c=4,l=1,h=2,d=3,f=20,p=256,m=/[\x00-\x08\x0B\x0C\x0E-\x1F\x7F-\x84\x86-\x9F\uFFFE\uFFFF]|[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?:[^\uD800-\uDBFF]|^)[\uDC00-\uDFFF]/,E=/[\x85\u2028\u2029]/,g=/[,\[\]{}]/,_=/^(?:!|!!|![0-9A-Za-z-]+!)$/,M=/^(?:!|[^,\[\]{}])(?:%[0-9a-f]{2}|[0-9a-z\-#;/?:@&=+$,_.!~*'()\[\]])*$/i;function S(u){return Object.prototype.toString.call(u)}function b(u){return u===10||u===13}function C(u){return u===9||u===32}function R(u){return u===9||u===32||u===10||u===13}function v(u){return u===44||u===91||u===93||u===123||u===125}function A(u){if(u>=48&&u<=57)return u-48;const y=u|32;return y>=97&&y<=102?y-97+10:-1}function B(u){return u===120?2:u===117?4:u===85?8:0}function D(u){return u>=48&&u<=57?u-48:-1}function O(u){switch(u){case 48:return"\0";case 97:return"\x07";case 98:return"\b";case 116:return"	";case 9:return"	";case 110:return`
`;case 118:return"\v";case 102:return"\f";case 114:return"\r";case 101:return"\x1B";case 32:return" ";case 34:return'"';case 47:return"/";case 92:return"\\";case 78:return"";case 95:return" ";case 76:return"\u2028";case 80:return"\u2029";default:return""}}function W(u){return u<=65535?String.fromCharCode(u):String.fromCharCode((u-65536>>10)+55296,(u-65536&1023)+56320)}function j(u,y,x){y==="__proto__"?Object.defineProperty(u,y,{configurable:!0,enumerable:!0,writable:!0,value:x}):u[y]=x}const F=new Array(256),Y=new Array(256);for(let u=0;u<256;u++)F[u]=O(u)?1:0,Y[u]=O(u);function ie(u,y){this.input=u,this.filename=y.filename||null,this.schema=y.schema||n,this.onWarning=y.onWarning||null,this.legacy=y.legacy||!1,this.json=y.json||!1,this.listener=y.listener||null,this.maxDepth=typeof y.maxDepth=="number"?y.maxDepth:100,this.maxTotalMergeKeys=typeof y.maxTotalMergeKeys=="number"?y.maxTotalMergeKeys:1e4,this.implicitTypes=this.schema.compiledImplicit,this.typeMap=this.schema.compiledTypeMap,this.length=u.length,this.position=0,this.line=0,this.lineStart=0,this.lineIndent=0,this.depth=0,this.totalMergeKeys=0,this.firstTabInLine=-1,this.documents=[],this.anchorMapTransactions=[]}function $(u,y){const x={name:u.filename,buffer:u.input.slice(0,-1),position:u.position,line:u.line,column:u.position-u.lineStart};return x.snippet=t(x),new e(y,x)}function re(u,y){throw $(u,y)}function ne(u,y){u.onWarning&&u.onWarning.call(null,$(u,y))}function K(u,y,x){const N=u.anchorMapTransactions;if(N.length!==0){const U=N[N.length-1];r.call(U,y)||(U[y]={existed:r.call(u.anchorMap,y),value:u.anchorMap[y]})}u.anchorMap[y]=x}function se(u){u.anchorMapTransactions.push(Object.create(null))}function de(u){const y=u.anchorMapTransactions.pop(),x=u.anchorMapTransactions;if(x.length===0)return;const N=x[x.length-1],U=Object.keys(y);for(let z=0,Z=U.length;z<Z;z+=1){const V=U[z];r.call(N,V)||(N[V]=y[V])}}function he(u){const y=u.anchorMapTransactions.pop(),x=Object.keys(y);for(let N=x.length-1;N>=0;N-=1){const U=y[x[N]];U.existed?u.anchorMap[x[N]]=U.value:delete u.anchorMap[x[N]]}}function ae(u){return{position:u.position,line:u.line,lineStart:u.lineStart,lineIndent:u.lineIndent,firstTabInLine:u.firstTabInLine,tag:u.tag,anchor:u.anchor,kind:u.kind,result:u.result}}function _e(u,y){u.position=y.position,u.line=y.line,u.lineStart=y.lineStart,u.lineIndent=y.lineIndent,u.firstTabInLine=y.firstTabInLine,u.tag=y.tag,u.anchor=y.anchor,u.kind=y.kind,u.result=y.result}const xe={YAML:function(y,x,N){y.version!==null&&re(y,"duplication of %YAML directive"),N.length!==1&&re(y,"YAML directive accepts exactly one argument");const U=/^([0-9]+)\.([0-9]+)$/.exec(N[0]);U===null&&re(y,"ill-formed argument of the YAML directive");const z=parseInt(U[1],10),Z=parseInt(U[2],10);z!==1&&re(y,"unacceptable YAML version of the document"),y.version=N[0],y.checkLineBreaks=Z<2,Z!==1&&Z!==2&&ne(y,"unsupported YAML version of the document")},TAG:function(y,x,N){let U;N.length!==2&&re(y,"TAG directive accepts exactly two arguments");const z=N[0];U=N[1],_.test(z)||re(y,"ill-formed tag handle (first argument) of the TAG directive"),r.call(y.tagMap,z)&&re(y,'there is a previously declared suffix for "'+z+'" tag handle'),M.test(U)||re(y,"ill-formed tag prefix (second argument) of the TAG directive");try{U=decodeURIComponent(U)}catch{re(y,"tag prefix is malformed: "+U)}y.tagMap[z]=U}};function me(u,y,x,N){if(y<x){const U=u.input.slice(y,x);if(N)for(let z=0,Z=U.length;z<Z;z+=1){const V=U.charCodeAt(z);V===9||V>=32&&V<=1114111||re(u,"expected valid JSON character")}else m.test(U)&&re(u,"the stream contains non-printable characters");u.result+=U}}function Me(u){u.totalMergeKeys++,u.maxTotalMergeKeys!==-1&&u.totalMergeKeys>u.maxTotalMergeKeys&&re(u,"merge keys exceeded maxTotalMergeKeys ("+u.maxTotalMergeKeys+")")}function ze(u,y,x,N){i.isObject(x)||re(u,"cannot merge mappings; the provided source object is unacceptable"),Me(u);const U=Object.keys(x);for(let z=0,Z=U.length;z<Z;z+=1){const V=U[z];Me(u),r.call(y,V)||(j(y,V,x[V]),N[V]=!0)}}function tt(u){if(Array.isArray(u)){let y="";for(let x=0;x<u.length;x++){if(x===f||y.length===p)return y+"...";let N=u[x];if(Array.isArray(N))return null;x>0&&(y+=",");const U=p-y.length;if(N==null)N="";else if(typeof N=="object"){const Z=S(N);Z==="[object Object]"?N="[object Object]":Z==="[object Uint8Array]"&&(N="[Binary]")}const z=String(N);if(z.length>U)return y+z.slice(0,U)+"...";y+=z}return y}if(typeof u=="object"&&u!==null){const y=S(u);if(y==="[object Object]")return"[object Object]";if(y==="[object Uint8Array]")return null}return String(u)}function ke(u,y,x,N,U,z,Z,V,q){const oe=tt(U);if(oe===null&&re(u,Array.isArray(U)?"nested arrays are not supported inside keys":"binary keys are not supported"),U=oe,y===null&&(y={}),N==="tag:yaml.org,2002:merge")if(Array.isArray(z)){z.length>100&&re(u,"abnormal merge sequence size");for(let I=0,Q=z.length;I<Q;I+=1)ze(u,y,z[I],x)}else ze(u,y,z,x);else!u.json&&!r.call(x,U)&&r.call(y,U)&&(u.line=Z||u.line,u.lineStart=V||u.lineStart,u.position=q||u.position,re(u,"duplicated mapping key")),j(y,U,z),delete x[U];return y}function rt(u){const y=u.input.charCodeAt(u.position);y===10?u.position++:y===13?(u.position++,u.input.charCodeAt(u.position)===10&&u.position++):re(u,"a line break is expected"),u.line+=1,u.lineStart=u.position,u.firstTabInLine=-1}function Ye(u,y,x){let N=0,U=u.input.charCodeAt(u.position);for(;U!==0;){for(;C(U);)U===9&&u.firstTabInLine===-1&&(u.firstTabInLine=u.position),U=u.input.charCodeAt(++u.position);if(y&&U===35)do U=u.input.charCodeAt(++u.position);while(U!==10&&U!==13&&U!==0);if(b(U))for(rt(u),U=u.input.charCodeAt(u.position),N++,u.lineIndent=0;U===32;)u.lineIndent++,U=u.input.charCodeAt(++u.position);else break}return x!==-1&&N!==0&&u.lineIndent<x&&ne(u,"deficient indentation"),N}function Je(u){let y=u.position,x=u.input.charCodeAt(y);return!!((x===45||x===46)&&x===u.input.charCodeAt(y+1)&&x===u.input.charCodeAt(y+2)&&(y+=3,x=u.input.charCodeAt(y),x===0||R(x)))}function Tt(u,y){y===1?u.result+=" ":y>1&&(u.result+=i.repeat(`
`,y-1))}function Rt(u,y,x){let N,U,z,Z,V,q;const oe=u.kind,I=u.result;let Q=u.input.charCodeAt(u.position);if(R(Q)||v(Q)||Q===35||Q===38||Q===42||Q===33||Q===124||Q===62||Q===39||Q===34||Q===37||Q===64||Q===96)return!1;if(Q===63||Q===45){const te=u.input.charCodeAt(u.position+1);if(R(te)||x&&v(te))return!1}for(u.kind="scalar",u.result="",N=U=u.position,z=!1;Q!==0;){if(Q===58){const te=u.input.charCodeAt(u.position+1);if(R(te)||x&&v(te))break}else if(Q===35){const te=u.input.charCodeAt(u.position-1);if(R(te))break}else{if(u.position===u.lineStart&&Je(u)||x&&v(Q))break;if(b(Q))if(Z=u.line,V=u.lineStart,q=u.lineIndent,Ye(u,!1,-1),u.lineIndent>=y){z=!0,Q=u.input.charCodeAt(u.position);continue}else{u.position=U,u.line=Z,u.lineStart=V,u.lineIndent=q;break}}z&&(me(u,N,U,!1),Tt(u,u.line-Z),N=U=u.position,z=!1),C(Q)||(U=u.position+1),Q=u.input.charCodeAt(++u.position)}return me(u,N,U,!1),u.result?!0:(u.kind=oe,u.result=I,!1)}function It(u,y){let x,N,U=u.input.charCodeAt(u.position);if(U!==39)return!1;for(u.kind="scalar",u.result="",u.position++,x=N=u.position;(U=u.input.charCodeAt(u.position))!==0;)if(U===39)if(me(u,x,u.position,!0),U=u.input.charCodeAt(++u.position),U===39)x=u.position,u.position++,N=u.position;else return!0;else b(U)?(me(u,x,N,!0),Tt(u,Ye(u,!1,y)),x=N=u.position):u.position===u.lineStart&&Je(u)?re(u,"unexpected end of the document within a single quoted scalar"):(u.position++,C(U)||(N=u.position));re(u,"unexpected end of the stream within a single quoted scalar")}function bt(u,y){let x,N,U,z=u.input.charCodeAt(u.position);if(z!==34)return!1;for(u.kind="scalar",u.result="",u.position++,x=N=u.position;(z=u.input.charCodeAt(u.position))!==0;){if(z===34)return me(u,x,u.position,!0),u.position++,!0;if(z===92){if(me(u,x,u.position,!0),z=u.input.charCodeAt(++u.position),b(z))Ye(u,!1,y);else if(z<256&&F[z])u.result+=Y[z],u.position++;else if((U=B(z))>0){let Z=U,V=0;for(;Z>0;Z--)z=u.input.charCodeAt(++u.position),(U=A(z))>=0?V=(V<<4)+U:re(u,"expected hexadecimal character");u.result+=W(V),u.position++}else re(u,"unknown escape sequence");x=N=u.position}else b(z)?(me(u,x,N,!0),Tt(u,Ye(u,!1,y)),x=N=u.position):u.position===u.lineStart&&Je(u)?re(u,"unexpected end of the document within a double quoted scalar"):(u.position++,C(z)||(N=u.position))}re(u,"unexpected end of the stream within a double quoted scalar")}function an(u,y){let x=!0,N,U,z;const Z=u.tag;let V;const q=u.anchor;let oe,I,Q,te;const ye=Object.create(null);let pe,ve,Ee,Fe=u.input.charCodeAt(u.position);if(Fe===91)oe=93,te=!1,V=[];else if(Fe===123)oe=125,te=!0,V={};else return!1;for(u.anchor!==null&&K(u,u.anchor,V),Fe=u.input.charCodeAt(++u.position);Fe!==0;){if(Ye(u,!0,y),Fe=u.input.charCodeAt(u.position),Fe===oe)return u.position++,u.tag=Z,u.anchor=q,u.kind=te?"mapping":"sequence",u.result=V,!0;if(x?Fe===44&&re(u,"expected the node content, but found ','"):re(u,"missed comma between flow collection entries"),ve=pe=Ee=null,I=Q=!1,Fe===63){const Se=u.input.charCodeAt(u.position+1);R(Se)&&(I=Q=!0,u.position++,Ye(u,!0,y))}N=u.line,U=u.lineStart,z=u.position,je(u,y,s,!1,!0),ve=u.tag,pe=u.result,Ye(u,!0,y),Fe=u.input.charCodeAt(u.position),(Q||u.line===N)&&Fe===58&&(I=!0,Fe=u.input.charCodeAt(++u.position),Ye(u,!0,y),je(u,y,s,!1,!0),Ee=u.result),te?ke(u,V,ye,ve,pe,Ee,N,U,z):I?V.push(ke(u,null,ye,ve,pe,Ee,N,U,z)):V.push(pe),Ye(u,!0,y),Fe=u.input.charCodeAt(u.position),Fe===44?(x=!0,Fe=u.input.charCodeAt(++u.position)):x=!1}re(u,"unexpected end of the stream within a flow collection")}function ht(u,y){let x,N=l,U=!1,z=!1,Z=y,V=0,q=!1,oe,I=u.input.charCodeAt(u.position);if(I===124)x=!1;else if(I===62)x=!0;else return!1;for(u.kind="scalar",u.result="";I!==0;)if(I=u.input.charCodeAt(++u.position),I===43||I===45)l===N?N=I===43?d:h:re(u,"repeat of a chomping mode identifier");else if((oe=D(I))>=0)oe===0?re(u,"bad explicit indentation width of a block scalar; it cannot be less than one"):z?re(u,"repeat of an indentation width identifier"):(Z=y+oe-1,z=!0);else break;if(C(I)){do I=u.input.charCodeAt(++u.position);while(C(I));if(I===35)do I=u.input.charCodeAt(++u.position);while(!b(I)&&I!==0)}for(;I!==0;){for(rt(u),u.lineIndent=0,I=u.input.charCodeAt(u.position);(!z||u.lineIndent<Z)&&I===32;)u.lineIndent++,I=u.input.charCodeAt(++u.position);if(!z&&u.lineIndent>Z&&(Z=u.lineIndent),b(I)){V++;continue}if(!z&&Z===0&&re(u,"missing indentation for block scalar"),u.lineIndent<Z){N===d?u.result+=i.repeat(`
`,U?1+V:V):N===l&&U&&(u.result+=`
`);break}x?C(I)?(q=!0,u.result+=i.repeat(`
`,U?1+V:V)):q?(q=!1,u.result+=i.repeat(`
`,V+1)):V===0?U&&(u.result+=" "):u.result+=i.repeat(`
`,V):u.result+=i.repeat(`
`,U?1+V:V),U=!0,z=!0,V=0;const Q=u.position;for(;!b(I)&&I!==0;)I=u.input.charCodeAt(++u.position);me(u,Q,u.position,!1)}return!0}function Yt(u,y){const x=u.tag,N=u.anchor,U=[];let z=!1;if(u.firstTabInLine!==-1)return!1;u.anchor!==null&&K(u,u.anchor,U);let Z=u.input.charCodeAt(u.position);for(;Z!==0&&(u.firstTabInLine!==-1&&(u.position=u.firstTabInLine,re(u,"tab characters must not be used in indentation")),Z===45);){const V=u.input.charCodeAt(u.position+1);if(!R(V))break;if(z=!0,u.position++,Ye(u,!0,-1)&&u.lineIndent<=y){U.push(null),Z=u.input.charCodeAt(u.position);continue}const q=u.line;if(je(u,y,a,!1,!0),U.push(u.result),Ye(u,!0,-1),Z=u.input.charCodeAt(u.position),(u.line===q||u.lineIndent>y)&&Z!==0)re(u,"bad indentation of a sequence entry");else if(u.lineIndent<y)break}return z?(u.tag=x,u.anchor=N,u.kind="sequence",u.result=U,!0):!1}function Bt(u,y,x){let N,U,z,Z;const V=u.tag,q=u.anchor,oe={},I=Object.create(null);let Q=null,te=null,ye=null,pe=!1,ve=!1;if(u.firstTabInLine!==-1)return!1;u.anchor!==null&&K(u,u.anchor,oe);let Ee=u.input.charCodeAt(u.position);for(;Ee!==0;){!pe&&u.firstTabInLine!==-1&&(u.position=u.firstTabInLine,re(u,"tab characters must not be used in indentation"));const Fe=u.input.charCodeAt(u.position+1),Se=u.line;if((Ee===63||Ee===58)&&R(Fe))Ee===63?(pe&&(ke(u,oe,I,Q,te,null,U,z,Z),Q=te=ye=null),ve=!0,pe=!0,N=!0):pe?(pe=!1,N=!0):re(u,"incomplete explicit mapping pair; a key node is missed; or followed by a non-tabulated empty line"),u.position+=1,Ee=Fe;else{if(U=u.line,z=u.lineStart,Z=u.position,!je(u,x,o,!1,!0))break;if(u.line===Se){for(Ee=u.input.charCodeAt(u.position);C(Ee);)Ee=u.input.charCodeAt(++u.position);if(Ee===58)Ee=u.input.charCodeAt(++u.position),R(Ee)||re(u,"a whitespace character is expected after the key-value separator within a block mapping"),pe&&(ke(u,oe,I,Q,te,null,U,z,Z),Q=te=ye=null),ve=!0,pe=!1,N=!1,Q=u.tag,te=u.result;else if(ve)re(u,"can not read an implicit mapping pair; a colon is missed");else return u.tag=V,u.anchor=q,!0}else if(ve)re(u,"can not read a block mapping entry; a multiline key may not be an implicit key");else return u.tag=V,u.anchor=q,!0}if((u.line===Se||u.lineIndent>y)&&(pe&&(U=u.line,z=u.lineStart,Z=u.position),je(u,y,c,!0,N)&&(pe?te=u.result:ye=u.result),pe||(ke(u,oe,I,Q,te,ye,U,z,Z),Q=te=ye=null),Ye(u,!0,-1),Ee=u.input.charCodeAt(u.position)),(u.line===Se||u.lineIndent>y)&&Ee!==0)re(u,"bad indentation of a mapping entry");else if(u.lineIndent<y)break}return pe&&ke(u,oe,I,Q,te,null,U,z,Z),ve&&(u.tag=V,u.anchor=q,u.kind="mapping",u.result=oe),ve}function qt(u){let y=!1,x=!1,N,U,z=u.input.charCodeAt(u.position);if(z!==33)return!1;u.tag!==null&&re(u,"duplication of a tag property"),z=u.input.charCodeAt(++u.position),z===60?(y=!0,z=u.input.charCodeAt(++u.position)):z===33?(x=!0,N="!!",z=u.input.charCodeAt(++u.position)):N="!";let Z=u.position;if(y){do z=u.input.charCodeAt(++u.position);while(z!==0&&z!==62);u.position<u.length?(U=u.input.slice(Z,u.position),z=u.input.charCodeAt(++u.position)):re(u,"unexpected end of the stream within a verbatim tag")}else{for(;z!==0&&!R(z);)z===33&&(x?re(u,"tag suffix cannot contain exclamation marks"):(N=u.input.slice(Z-1,u.position+1),_.test(N)||re(u,"named tag handle cannot contain such characters"),x=!0,Z=u.position+1)),z=u.input.charCodeAt(++u.position);U=u.input.slice(Z,u.position),g.test(U)&&re(u,"tag suffix cannot contain flow indicator characters")}U&&!M.test(U)&&re(u,"tag name cannot contain such characters: "+U);try{U=decodeURIComponent(U)}catch{re(u,"tag name is malformed: "+U)}return y?u.tag=U:r.call(u.tagMap,N)?u.tag=u.tagMap[N]+U:N==="!"?u.tag="!"+U:N==="!!"?u.tag="tag:yaml.org,2002:"+U:re(u,'undeclared tag handle "'+N+'"'),!0}function X(u){let y=u.input.charCodeAt(u.position);if(y!==38)return!1;u.anchor!==null&&re(u,"duplication of an anchor property"),y=u.input.charCodeAt(++u.position);const x=u.position;for(;y!==0&&!R(y)&&!v(y);)y=u.input.charCodeAt(++u.position);return u.position===x&&re(u,"name of an anchor node must contain at least one character"),u.anchor=u.input.slice(x,u.position),!0}function Te(u){let y=u.input.charCodeAt(u.position);if(y!==42)return!1;y=u.input.charCodeAt(++u.position);const x=u.position;for(;y!==0&&!R(y)&&!v(y);)y=u.input.charCodeAt(++u.position);u.position===x&&re(u,"name of an alias node must contain at least one character");const N=u.input.slice(x,u.position);return r.call(u.anchorMap,N)||re(u,'unidentified alias "'+N+'"'),u.result=u.anchorMap[N],Ye(u,!0,-1),!0}function Ke(u,y,x,N){const U=ae(u);return se(u),_e(u,y),u.tag=null,u.anchor=null,u.kind=null,u.result=null,Bt(u,x,N)&&u.kind==="mapping"?(de(u),!0):(he(u),_e(u,U),!1)}function je(u,y,x,N,U){let z,Z,V=1,q=!1,oe=!1,I=null,Q,te,ye;u.depth>=u.maxDepth&&re(u,"nesting exceeded maxDepth ("+u.maxDepth+")"),u.depth+=1,u.listener!==null&&u.listener("open",u),u.tag=null,u.anchor=null,u.kind=null,u.result=null;const pe=z=Z=c===x||a===x;if(N&&Ye(u,!0,-1)&&(q=!0,u.lineIndent>y?V=1:u.lineIndent===y?V=0:u.lineIndent<y&&(V=-1)),V===1)for(;;){const ve=u.input.charCodeAt(u.position),Ee=ae(u);if(q&&(ve===33&&u.tag!==null||ve===38&&u.anchor!==null)||!qt(u)&&!X(u))break;I===null&&(I=Ee),Ye(u,!0,-1)?(q=!0,Z=pe,u.lineIndent>y?V=1:u.lineIndent===y?V=0:u.lineIndent<y&&(V=-1)):Z=!1}if(Z&&(Z=q||U),V===1||c===x)if(s===x||o===x?te=y:te=y+1,ye=u.position-u.lineStart,V===1)if(Z&&(Yt(u,ye)||Bt(u,ye,te))||an(u,te))oe=!0;else{const ve=u.input.charCodeAt(u.position);I!==null&&pe&&!Z&&ve!==124&&ve!==62&&Ke(u,I,I.position-I.lineStart,te)||z&&ht(u,te)||It(u,te)||bt(u,te)?oe=!0:Te(u)?(oe=!0,(u.tag!==null||u.anchor!==null)&&re(u,"alias node should not have any properties")):Rt(u,te,s===x)&&(oe=!0,u.tag===null&&(u.tag="?")),u.anchor!==null&&K(u,u.anchor,u.result)}else V===0&&(oe=Z&&Yt(u,ye));if(u.tag===null)u.anchor!==null&&K(u,u.anchor,u.result);else if(u.tag==="?"){u.result!==null&&u.kind!=="scalar"&&re(u,'unacceptable node kind for !<?> tag; it should be "scalar", not "'+u.kind+'"');for(let ve=0,Ee=u.implicitTypes.length;ve<Ee;ve+=1)if(Q=u.implicitTypes[ve],Q.resolve(u.result)){u.result=Q.construct(u.result),u.tag=Q.tag,u.anchor!==null&&K(u,u.anchor,u.result);break}}else if(u.tag!=="!"){if(r.call(u.typeMap[u.kind||"fallback"],u.tag))Q=u.typeMap[u.kind||"fallback"][u.tag];else{Q=null;const ve=u.typeMap.multi[u.kind||"fallback"];for(let Ee=0,Fe=ve.length;Ee<Fe;Ee+=1)if(u.tag.slice(0,ve[Ee].tag.length)===ve[Ee].tag){Q=ve[Ee];break}}Q||re(u,"unknown tag !<"+u.tag+">"),u.result!==null&&Q.kind!==u.kind&&re(u,"unacceptable node kind for !<"+u.tag+'> tag; it should be "'+Q.kind+'", not "'+u.kind+'"'),Q.resolve(u.result,u.tag)?(u.result=Q.construct(u.result,u.tag),u.anchor!==null&&K(u,u.anchor,u.result)):re(u,"cannot resolve a node with !<"+u.tag+"> explicit tag")}return u.listener!==null&&u.listener("close",u),u.depth-=1,u.tag!==null||u.anchor!==null||oe}function we(u){const y=u.position;let x=!1,N;for(u.version=null,u.checkLineBreaks=u.legacy,u.tagMap=Object.create(null),u.anchorMap=Object.create(null);(N=u.input.charCodeAt(u.position))!==0&&(Ye(u,!0,-1),N=u.input.charCodeAt(u.position),!(u.lineIndent>0||N!==37));){x=!0,N=u.input.charCodeAt(++u.position);let U=u.position;for(;N!==0&&!R(N);)N=u.input.charCodeAt(++u.position);const z=u.input.slice(U,u.position),Z=[];for(z.length<1&&re(u,"directive name must not be less than one character in length");N!==0;){for(;C(N);)N=u.input.charCodeAt(++u.position);if(N===35){do N=u.input.charCodeAt(++u.position);while(N!==0&&!b(N));break}if(b(N))break;for(U=u.position;N!==0&&!R(N);)N=u.input.charCodeAt(++u.position);Z.push(u.input.slice(U,u.position))}N!==0&&rt(u),r.call(xe,z)?xe[z](u,z,Z):ne(u,'unknown document directive "'+z+'"')}if(Ye(u,!0,-1),u.lineIndent===0&&u.input.charCodeAt(u.position)===45&&u.input.charCodeAt(u.position+1)===45&&u.input.charCodeAt(u.position+2)===45?(u.position+=3,Ye(u,!0,-1)):x&&re(u,"directives end mark is expected"),je(u,u.lineIndent-1,c,!1,!0),Ye(u,!0,-1),u.checkLineBreaks&&E.test(u.input.slice(y,u.position))&&ne(u,"non-ASCII line breaks are interpreted as content"),u.documents.push(u.result),u.position===u.lineStart&&Je(u)){u.input.charCodeAt(u.position)===46&&(u.position+=3,Ye(u,!0,-1));return}u.position<u.length-1&&re(u,"end of the stream or a document separator is expected")}function Mt(u,y){u=String(u),y=y||{},u.length!==0&&(u.charCodeAt(u.length-1)!==10&&u.charCodeAt(u.length-1)!==13&&(u+=`
`),u.charCodeAt(0)===65279&&(u=u.slice(1)));const x=new ie(u,y),N=u.indexOf("\0");for(N!==-1&&(x.position=N,re(x,"null byte is not allowed in input")),x.input+="\0";x.input.charCodeAt(x.position)===32;)x.lineIndent+=1,x.position+=1;for(;x.position<x.length-1;)we(x);return x.documents}function Oe(u,y,x){y!==null&&typeof y=="object"&&typeof x>"u"&&(x=y,y=null);const N=Mt(u,x);if(typeof y!="function")return N;for(let U=0,z=N.length;U<z;U+=1)y(N[U])}function $e(u,y){const x=Mt(u,y);if(x.length!==0){if(x.length===1)return x[0];throw new e("expected a single document in the stream, but found more")}}return $a.loadAll=Oe,$a.load=$e,$a}var xu={},wp;function Mx(){if(wp)return xu;wp=1;const i=Na(),e=Ua(),t=Ff(),n=Object.prototype.toString,r=Object.prototype.hasOwnProperty,s=65279,o=9,a=10,c=13,l=32,h=33,d=34,f=35,p=37,m=38,E=39,g=42,_=44,M=45,S=58,b=61,C=62,R=63,v=64,A=91,B=93,D=96,O=123,W=124,j=125,F={};F[0]="\\0",F[7]="\\a",F[8]="\\b",F[9]="\\t",F[10]="\\n",F[11]="\\v",F[12]="\\f",F[13]="\\r",F[27]="\\e",F[34]='\\"',F[92]="\\\\",F[133]="\\N",F[160]="\\_",F[8232]="\\L",F[8233]="\\P";const Y=["y","Y","yes","Yes","YES","on","On","ON","n","N","no","No","NO","off","Off","OFF"],ie=/^[-+]?[0-9_]+(?::[0-9_]+)+(?:\.[0-9_]*)?$/;function $(x,N){if(N===null)return{};const U={},z=Object.keys(N);for(let Z=0,V=z.length;Z<V;Z+=1){let q=z[Z],oe=String(N[q]);q.slice(0,2)==="!!"&&(q="tag:yaml.org,2002:"+q.slice(2));const I=x.compiledTypeMap.fallback[q];I&&r.call(I.styleAliases,oe)&&(oe=I.styleAliases[oe]),U[q]=oe}return U}function re(x){let N,U;const z=x.toString(16).toUpperCase();if(x<=255)N="x",U=2;else if(x<=65535)N="u",U=4;else if(x<=4294967295)N="U",U=8;else throw new e("code point within a string may not be greater than 0xFFFFFFFF");return"\\"+N+i.repeat("0",U-z.length)+z}const ne=1,K=2;function se(x){this.schema=x.schema||t,this.indent=Math.max(1,x.indent||2),this.noArrayIndent=x.noArrayIndent||!1,this.skipInvalid=x.skipInvalid||!1,this.flowLevel=i.isNothing(x.flowLevel)?-1:x.flowLevel,this.styleMap=$(this.schema,x.styles||null),this.sortKeys=x.sortKeys||!1,this.lineWidth=x.lineWidth||80,this.noRefs=x.noRefs||!1,this.noCompatMode=x.noCompatMode||!1,this.condenseFlow=x.condenseFlow||!1,this.quotingType=x.quotingType==='"'?K:ne,this.forceQuotes=x.forceQuotes||!1,this.replacer=typeof x.replacer=="function"?x.replacer:null,this.implicitTypes=this.schema.compiledImplicit,this.explicitTypes=this.schema.compiledExplicit,this.tag=null,this.result="",this.duplicates=[],this.usedDuplicates=null}function de(x,N){const U=i.repeat(" ",N);let z=0,Z="";const V=x.length;for(;z<V;){let q;const oe=x.indexOf(`
`,z);oe===-1?(q=x.slice(z),z=V):(q=x.slice(z,oe+1),z=oe+1),q.length&&q!==`
`&&(Z+=U),Z+=q}return Z}function he(x,N){return`
`+i.repeat(" ",x.indent*N)}function ae(x,N){for(let U=0,z=x.implicitTypes.length;U<z;U+=1)if(x.implicitTypes[U].resolve(N))return!0;return!1}function _e(x){return x===l||x===o}function xe(x){return x>=32&&x<=126||x>=161&&x<=55295&&x!==8232&&x!==8233||x>=57344&&x<=65533&&x!==s||x>=65536&&x<=1114111}function me(x){return xe(x)&&x!==s&&x!==c&&x!==a}function Me(x,N,U){const z=me(x),Z=z&&!_e(x);return(U?z:z&&x!==_&&x!==A&&x!==B&&x!==O&&x!==j)&&x!==f&&!(N===S&&!Z)||me(N)&&!_e(N)&&x===f||N===S&&Z}function ze(x){return xe(x)&&x!==s&&!_e(x)&&x!==M&&x!==R&&x!==S&&x!==_&&x!==A&&x!==B&&x!==O&&x!==j&&x!==f&&x!==m&&x!==g&&x!==h&&x!==W&&x!==b&&x!==C&&x!==E&&x!==d&&x!==p&&x!==v&&x!==D}function tt(x){return!_e(x)&&x!==S}function ke(x,N){const U=x.charCodeAt(N);let z;return U>=55296&&U<=56319&&N+1<x.length&&(z=x.charCodeAt(N+1),z>=56320&&z<=57343)?(U-55296)*1024+z-56320+65536:U}function rt(x){return/^\n* /.test(x)}const Ye=1,Je=2,Tt=3,Rt=4,It=5;function bt(x,N,U,z,Z,V,q,oe){let I,Q=0,te=null,ye=!1,pe=!1;const ve=z!==-1;let Ee=-1,Fe=ze(ke(x,0))&&tt(ke(x,x.length-1));if(N||q)for(I=0;I<x.length;Q>=65536?I+=2:I++){if(Q=ke(x,I),!xe(Q))return It;Fe=Fe&&Me(Q,te,oe),te=Q}else{for(I=0;I<x.length;Q>=65536?I+=2:I++){if(Q=ke(x,I),Q===a)ye=!0,ve&&(pe=pe||I-Ee-1>z&&x[Ee+1]!==" ",Ee=I);else if(!xe(Q))return It;Fe=Fe&&Me(Q,te,oe),te=Q}pe=pe||ve&&I-Ee-1>z&&x[Ee+1]!==" "}return!ye&&!pe?Fe&&!q&&!Z(x)?Ye:V===K?It:Je:U>9&&rt(x)?It:q?V===K?It:Je:pe?Rt:Tt}function an(x,N,U,z,Z){x.dump=(function(){if(N.length===0)return x.quotingType===K?'""':"''";if(!x.noCompatMode&&(Y.indexOf(N)!==-1||ie.test(N)))return x.quotingType===K?'"'+N+'"':"'"+N+"'";const V=x.indent*Math.max(1,U),q=x.lineWidth===-1?-1:Math.max(Math.min(x.lineWidth,40),x.lineWidth-V),oe=z||x.flowLevel>-1&&U>=x.flowLevel;function I(Q){return ae(x,Q)}switch(bt(N,oe,x.indent,q,I,x.quotingType,x.forceQuotes&&!z,Z)){case Ye:return N;case Je:return"'"+N.replace(/'/g,"''")+"'";case Tt:return"|"+ht(N,x.indent)+Yt(de(N,V));case Rt:return">"+ht(N,x.indent)+Yt(de(Bt(N,q),V));case It:return'"'+X(N)+'"';default:throw new e("impossible error: invalid scalar style")}})()}function ht(x,N){const U=rt(x)?String(N):"",z=x[x.length-1]===`
`,V=z&&(x[x.length-2]===`
`||x===`
`)?"+":z?"":"-";return U+V+`
`}function Yt(x){return x[x.length-1]===`
`?x.slice(0,-1):x}function Bt(x,N){const U=/(\n+)([^\n]*)/g;let z=(function(){let oe=x.indexOf(`
`);return oe=oe!==-1?oe:x.length,U.lastIndex=oe,qt(x.slice(0,oe),N)})(),Z=x[0]===`
`||x[0]===" ",V,q;for(;q=U.exec(x);){const oe=q[1],I=q[2];V=I[0]===" ",z+=oe+(!Z&&!V&&I!==""?`
`:"")+qt(I,N),Z=V}return z}function qt(x,N){if(x===""||x[0]===" ")return x;const U=/ [^ ]/g;let z,Z=0,V,q=0,oe=0,I="";for(;z=U.exec(x);)oe=z.index,oe-Z>N&&(V=q>Z?q:oe,I+=`
`+x.slice(Z,V),Z=V+1),q=oe;return I+=`
`,x.length-Z>N&&q>Z?I+=x.slice(Z,q)+`
`+x.slice(q+1):I+=x.slice(Z),I.slice(1)}function X(x){let N="",U=0;for(let z=0;z<x.length;U>=65536?z+=2:z++){U=ke(x,z);const Z=F[U];!Z&&xe(U)?(N+=x[z],U>=65536&&(N+=x[z+1])):N+=Z||re(U)}return N}function Te(x,N,U){let z="";const Z=x.tag;for(let V=0,q=U.length;V<q;V+=1){let oe=U[V];x.replacer&&(oe=x.replacer.call(U,String(V),oe)),(Oe(x,N,oe,!1,!1)||typeof oe>"u"&&Oe(x,N,null,!1,!1))&&(z!==""&&(z+=","+(x.condenseFlow?"":" ")),z+=x.dump)}x.tag=Z,x.dump="["+z+"]"}function Ke(x,N,U,z){let Z="";const V=x.tag;for(let q=0,oe=U.length;q<oe;q+=1){let I=U[q];x.replacer&&(I=x.replacer.call(U,String(q),I)),(Oe(x,N+1,I,!0,!0,!1,!0)||typeof I>"u"&&Oe(x,N+1,null,!0,!0,!1,!0))&&((!z||Z!=="")&&(Z+=he(x,N)),x.dump&&a===x.dump.charCodeAt(0)?Z+="-":Z+="- ",Z+=x.dump)}x.tag=V,x.dump=Z||"[]"}function je(x,N,U){let z="";const Z=x.tag,V=Object.keys(U);for(let q=0,oe=V.length;q<oe;q+=1){let I="";z!==""&&(I+=", "),x.condenseFlow&&(I+='"');const Q=V[q];let te=U[Q];x.replacer&&(te=x.replacer.call(U,Q,te)),Oe(x,N,Q,!1,!1)&&(x.dump.length>1024&&(I+="? "),I+=x.dump+(x.condenseFlow?'"':"")+":"+(x.condenseFlow?"":" "),Oe(x,N,te,!1,!1)&&(I+=x.dump,z+=I))}x.tag=Z,x.dump="{"+z+"}"}function we(x,N,U,z){let Z="";const V=x.tag,q=Object.keys(U);if(x.sortKeys===!0)q.sort();else if(typeof x.sortKeys=="function")q.sort(x.sortKeys);else if(x.sortKeys)throw new e("sortKeys must be a boolean or a function");for(let oe=0,I=q.length;oe<I;oe+=1){let Q="";(!z||Z!=="")&&(Q+=he(x,N));const te=q[oe];let ye=U[te];if(x.replacer&&(ye=x.replacer.call(U,te,ye)),!Oe(x,N+1,te,!0,!0,!0))continue;const pe=x.tag!==null&&x.tag!=="?"||x.dump&&x.dump.length>1024;pe&&(x.dump&&a===x.dump.charCodeAt(0)?Q+="?":Q+="? "),Q+=x.dump,pe&&(Q+=he(x,N)),Oe(x,N+1,ye,!0,pe)&&(x.dump&&a===x.dump.charCodeAt(0)?Q+=":":Q+=": ",Q+=x.dump,Z+=Q)}x.tag=V,x.dump=Z||"{}"}function Mt(x,N,U){const z=U?x.explicitTypes:x.implicitTypes;for(let Z=0,V=z.length;Z<V;Z+=1){const q=z[Z];if((q.instanceOf||q.predicate)&&(!q.instanceOf||typeof N=="object"&&N instanceof q.instanceOf)&&(!q.predicate||q.predicate(N))){if(U?q.multi&&q.representName?x.tag=q.representName(N):x.tag=q.tag:x.tag="?",q.represent){const oe=x.styleMap[q.tag]||q.defaultStyle;let I;if(n.call(q.represent)==="[object Function]")I=q.represent(N,oe);else if(r.call(q.represent,oe))I=q.represent[oe](N,oe);else throw new e("!<"+q.tag+'> tag resolver accepts not "'+oe+'" style');x.dump=I}return!0}}return!1}function Oe(x,N,U,z,Z,V,q){x.tag=null,x.dump=U,Mt(x,U,!1)||Mt(x,U,!0);const oe=n.call(x.dump),I=z;z&&(z=x.flowLevel<0||x.flowLevel>N);const Q=oe==="[object Object]"||oe==="[object Array]";let te,ye;if(Q&&(te=x.duplicates.indexOf(U),ye=te!==-1),(x.tag!==null&&x.tag!=="?"||ye||x.indent!==2&&N>0)&&(Z=!1),ye&&x.usedDuplicates[te])x.dump="*ref_"+te;else{if(Q&&ye&&!x.usedDuplicates[te]&&(x.usedDuplicates[te]=!0),oe==="[object Object]")z&&Object.keys(x.dump).length!==0?(we(x,N,x.dump,Z),ye&&(x.dump="&ref_"+te+x.dump)):(je(x,N,x.dump),ye&&(x.dump="&ref_"+te+" "+x.dump));else if(oe==="[object Array]")z&&x.dump.length!==0?(x.noArrayIndent&&!q&&N>0?Ke(x,N-1,x.dump,Z):Ke(x,N,x.dump,Z),ye&&(x.dump="&ref_"+te+x.dump)):(Te(x,N,x.dump),ye&&(x.dump="&ref_"+te+" "+x.dump));else if(oe==="[object String]")x.tag!=="?"&&an(x,x.dump,N,V,I);else{if(oe==="[object Undefined]")return!1;if(x.skipInvalid)return!1;throw new e("unacceptable kind of an object to dump "+oe)}if(x.tag!==null&&x.tag!=="?"){let pe=encodeURI(x.tag[0]==="!"?x.tag.slice(1):x.tag).replace(/!/g,"%21");x.tag[0]==="!"?pe="!"+pe:pe.slice(0,18)==="tag:yaml.org,2002:"?pe="!!"+pe.slice(18):pe="!<"+pe+">",x.dump=pe+" "+x.dump}}return!0}function $e(x,N){const U=[],z=[];u(x,U,z);const Z=z.length;for(let V=0;V<Z;V+=1)N.duplicates.push(U[z[V]]);N.usedDuplicates=new Array(Z)}function u(x,N,U){if(x!==null&&typeof x=="object"){const z=N.indexOf(x);if(z!==-1)U.indexOf(z)===-1&&U.push(z);else if(N.push(x),Array.isArray(x))for(let Z=0,V=x.length;Z<V;Z+=1)u(x[Z],N,U);else{const Z=Object.keys(x);for(let V=0,q=Z.length;V<q;V+=1)u(x[Z[V]],N,U)}}}function y(x,N){N=N||{};const U=new se(N);U.noRefs||$e(x,U);let z=x;return U.replacer&&(z=U.replacer.call({"":z},"",z)),Oe(U,0,z,!0,!0)?U.dump+`
`:""}return xu.dump=y,xu}var Ap;function bx(){if(Ap)return Xn;Ap=1;const i=Sx(),e=Mx();function t(n,r){return function(){throw new Error("Function yaml."+n+" is removed in js-yaml 4. Use yaml."+r+" instead, which is now safe by default.")}}return Xn.Type=ri(),Xn.Schema=g0(),Xn.FAILSAFE_SCHEMA=y0(),Xn.JSON_SCHEMA=w0(),Xn.CORE_SCHEMA=A0(),Xn.DEFAULT_SCHEMA=Ff(),Xn.load=i.load,Xn.loadAll=i.loadAll,Xn.dump=e.dump,Xn.YAMLException=Ua(),Xn.types={binary:C0(),float:E0(),map:x0(),null:S0(),pairs:L0(),set:D0(),timestamp:T0(),bool:M0(),int:b0(),merge:R0(),omap:P0(),seq:v0(),str:_0()},Xn.safeLoad=t("safeLoad","load"),Xn.safeLoadAll=t("safeLoadAll","loadAll"),Xn.safeDump=t("safeDump","dump"),Xn}var Ex=bx();const ac=xx(Ex),{Type:UR,Schema:OR,FAILSAFE_SCHEMA:FR,JSON_SCHEMA:kR,CORE_SCHEMA:BR,DEFAULT_SCHEMA:zR,load:HR,loadAll:GR,dump:VR,YAMLException:WR,types:XR,safeLoad:YR,safeLoadAll:qR,safeDump:$R}=ac;function Wl(i,e){return e==="json"?JSON.stringify(i,null,2)+`
`:ac.dump(i,{noRefs:!0,lineWidth:120,flowLevel:3,sortKeys:!1})}class Ma extends Error{constructor(e,t=null){super(e),this.line=t}line}function lc(i,e){const t=e??(/^\s*[{[]/.test(i)?"json":"yaml");let n;try{n=t==="json"?JSON.parse(i):ac.load(i,{schema:ac.JSON_SCHEMA})}catch(r){const s=r;throw new Ma(s.message.split(`
`)[0],s.mark?s.mark.line+1:null)}if(!n||typeof n!="object"||Array.isArray(n))throw new Ma("a ride file is a mapping (format, name, keyframes, …)");return n}function Ah(i,e){if(i.n===0)return 0;const t=Math.round((e-i.t[0])*i.rateHz);return Math.max(0,Math.min(i.n-1,t))}function wx(i,e,t,n){const r=Ah(i,t),s=Ah(i,n);if(s<=r)return null;const[o,a,c]=i.pos;let l=1/0,h=-1;for(let d=r;d<=s;d++){const f=(o[d]-e[0])**2+(a[d]-e[1])**2+(c[d]-e[2])**2;f<l&&(l=f,h=d)}return h<0?null:i.t[h]}const mi=(i,e=3)=>typeof i=="number"&&Number.isFinite(i)?i.toFixed(e):"—";function Ax({store:i}){const e=i.compileState,t=i.track,n=e.phase==="saving"||e.phase==="queued"||e.phase==="running",r=e.summary,s=r?.verification,o=s?.safety,a=s?.safe_stop,c=e.phase==="verified"&&!i.plannedSegments;return T("section",{class:"card compile","aria-label":"Compile",children:[T("div",{class:"row",children:[T("h2",{style:{margin:0},children:"Compile"}),e.phase==="idle"&&T("span",{class:"muted",children:"Compile plans the timing, checks every limit at the output rate and verifies the track independently."}),n&&T("div",{class:"progress",role:"status",children:[T("progress",{max:1,value:e.progress,"aria-label":"Compile progress"}),T("span",{class:"stage mono","data-stage":e.stage,children:e.stage||e.phase}),T("span",{class:"muted",children:[Math.round(e.progress*100)," %"]}),e.job&&T("button",{class:"small",onClick:()=>i.cancelCompile(),children:"Cancel"})]}),e.phase==="verified"&&T("span",{class:"verified","data-testid":"verified",children:"verified"}),e.phase==="verified"&&e.job?.reused_from&&T("span",{class:"muted",children:"(the same revision, rig and planner: the earlier verified track)"}),c&&T("span",{class:"muted",children:"· the ride was edited since this compile"}),(e.phase==="failed"||e.phase==="error"||e.phase==="cancelled")&&T("span",{class:"failed","data-testid":"compile-failed",children:e.phase==="cancelled"?"cancelled":"not feasible"}),T("span",{class:"spacer"}),i.trackLoading&&T("span",{class:"muted",children:["Loading the track: ",i.trackLoading.stage," ",Math.round(i.trackLoading.fraction*100)," %"]}),t&&T(lr,{children:[T("a",{href:t.url,download:`${t.fileName}.mcap`,"data-sha256":t.sha256,title:`sha256 ${t.sha256}`,children:"Download MCAP"}),T("span",{class:t.sha256===t.etag?"ok":"bad",title:"the file's sha256 against the service's ETag",children:t.sha256===t.etag?"sha256 = ETag ✓":"sha256 ≠ ETag"}),T("a",{href:t.reportUrl,download:`${t.fileName}.verification.json`,children:"Download report"})]})]}),e.phase==="verified"&&r&&T(lr,{children:[T("div",{class:"summary","data-testid":"summary",children:[T("div",{children:[T("b",{children:"Duration"}),mi(r.duration_s,3)," s · ",r.samples," samples"]}),T("div",{children:[T("b",{children:"Longest safe stop"}),mi(a?.max_stop_time_s,2)," s at ",mi(a?.at_time_s,2)," s (",mi(a?.max_stop_distance_m,2)," m farthest)"]}),T("div",{children:[T("b",{children:"Peak rider G"}),o?.peak_g?["x","y","z"].map(l=>`${l} ${mi(o.peak_g[l][0],2)}…${mi(o.peak_g[l][1],2)}`).join(" · "):"—"]}),T("div",{children:[T("b",{children:"MSDV [m/s^1.5]"}),o?.msdv_m_s15?["x","y","z"].map(l=>`${l} ${mi(o.msdv_m_s15[l],2)}`).join(" · "):"—"]}),t&&T("div",{children:[T("b",{children:"Track"}),(t.bytes/1e6).toFixed(1)," MB · loaded in ",(t.timings.ready_ms/1e3).toFixed(2)," s"]})]}),r.segments&&T("table",{class:"segs","aria-label":"Segments",children:[T("thead",{children:T("tr",{children:[T("th",{children:"segment"}),T("th",{children:"kind"}),T("th",{children:"keyframes"}),T("th",{children:"start s"}),T("th",{children:"duration s"}),T("th",{children:"timing"}),T("th",{children:"ratio to optimum"}),T("th",{children:"stretch"})]})}),T("tbody",{children:r.segments.map(l=>T("tr",{children:[T("td",{children:l.segment}),T("td",{children:l.kind}),T("td",{children:l.keyframes.join(", ")}),T("td",{children:mi(l.start_s,3)}),T("td",{children:mi(l.duration_s,3)}),T("td",{children:l.timing}),T("td",{children:l.ratio_to_optimal?l.ratio_to_optimal.toFixed(3):"—"}),T("td",{children:l.stretch_factor&&l.stretch_factor!==1?`×${l.stretch_factor.toFixed(3)}`:""})]},l.segment))})]})]}),(e.phase==="failed"||e.phase==="error")&&T("div",{class:"banner error",role:"alert","data-testid":"compile-error",style:{marginTop:"8px",flexDirection:"column",alignItems:"stretch"},children:[T("div",{children:e.message}),e.report&&T("div",{class:"row",children:[typeof e.report.keyframe=="number"&&T("button",{class:"small",onClick:()=>i.select(e.report.keyframe),children:["Show keyframe ",e.report.keyframe]}),typeof e.report.segment=="number"&&T("span",{children:["segment ",e.report.segment]}),e.report.constraint&&T("span",{children:["· ",e.report.constraint,e.report.cable?` (cable ${e.report.cable})`:""]}),typeof e.report.value=="number"&&T("span",{children:["· ",mi(e.report.value)," vs limit ",mi(e.report.limit)]}),typeof e.report.time_s=="number"&&T("span",{children:["· at ",mi(e.report.time_s)," s"]}),typeof e.report.min_feasible_duration_s=="number"&&T("span",{children:["· minimum feasible duration ",T("b",{children:[mi(e.report.min_feasible_duration_s)," s"]})]}),T("span",{class:"spacer"}),e.fixes.map(l=>T("button",{class:"primary small",title:l.title,onClick:()=>i.applyFix(l),children:l.label},l.label))]}),e.report&&T("details",{children:[T("summary",{children:"Report"}),T("pre",{class:"report",children:JSON.stringify(e.report,null,1)})]})]})]})}function na(i){const[,e]=xt(0);return gn(()=>{if(i)return i.subscribe(()=>e(t=>t+1))},[i]),i?.version??0}function Tx(i,e,t="application/octet-stream"){const n=URL.createObjectURL(new Blob([e],{type:t})),r=document.createElement("a");r.href=n,r.download=i,document.body.appendChild(r),r.click(),r.remove(),setTimeout(()=>URL.revokeObjectURL(n),1e3)}function Th(i){return new Promise(e=>{const t=document.createElement("input");t.type="file",t.accept=i,t.style.display="none",t.onchange=async()=>{const n=t.files?.[0];t.remove(),e(n?{name:n.name,text:await n.text()}:null)},document.body.appendChild(t),t.click()})}const Ho=["x","y","z","α","β","γ"];function zr(i){return i==null||Number.isNaN(i)?"":String(i)}function Za(i){return tn(i)?{kind:"motion",duration:zr(i.duration),amplitude:i.amplitude.map(zr),omega:i.omega_rad_s.map(zr),phase:(i.phase_deg??[0,0,0,0,0,0]).map(zr),ramp:i.ramp===void 0?"":zr(i.ramp),label:i.label??""}:{kind:"pose",pose:i.pose.map(zr),t:i.t===void 0||i.t===null?"":zr(i.t),hold:i.hold?zr(i.hold):"",stop:!!i.stop,interpolation:i.interpolation??"spline",label:i.label??""}}const Tp=i=>{const e=i.trim();if(e==="")return null;const t=Number(e);return Number.isFinite(t)?t:NaN};function Rx(i,e,t){const n=[],r=(d,f)=>`keyframes[${e}].${d}${f===void 0?"":`[${f}]`}`,s=(d,f,p)=>{const m=Tp(d);return m===null?(n.push({loc:r(f,p),msg:"is required"}),0):Number.isNaN(m)?(n.push({loc:r(f,p),msg:`"${d}" is not a number`}),0):m},o=(d,f)=>{const p=Tp(d);if(p!==null){if(Number.isNaN(p)){n.push({loc:r(f),msg:`"${d}" is not a number`});return}return p}};if(i.kind==="motion"){const d=t&&tn(t)?{...t}:{},f={...d,motion:"sine",duration:s(i.duration,"duration"),amplitude:i.amplitude.map((E,g)=>s(E,"amplitude",g)),omega_rad_s:i.omega.map((E,g)=>s(E,"omega_rad_s",g))},p=i.phase.map((E,g)=>s(E,"phase_deg",g));p.some(E=>E!==0)||d.phase_deg!==void 0?f.phase_deg=p:delete f.phase_deg;const m=o(i.ramp,"ramp");return m===void 0?delete f.ramp:f.ramp=m,i.label?f.label=i.label:delete f.label,{item:f,errors:n}}const c={...t&&!tn(t)?{...t}:{},pose:i.pose.map((d,f)=>s(d,"pose",f))},l=o(i.t,"t");l===void 0?delete c.t:c.t=l;const h=o(i.hold,"hold");return h===void 0||h===0?delete c.hold:c.hold=h,i.stop?c.stop=!0:delete c.stop,i.interpolation==="ptp"?c.interpolation="ptp":delete c.interpolation,i.label?c.label=i.label:delete c.label,{item:c,errors:n}}function yu(i,e,t){const n=i,r={omega_rad_s:"omega",phase_deg:"phase"}[e]??e,s=n[r];return Array.isArray(s)?s[t??0]:s}function Cx(i,e,t,n){const r=structuredClone(i),s={omega_rad_s:"omega",phase_deg:"phase"}[e]??e;return Array.isArray(r[s])?r[s][t??0]=n:r[s]=n,r}const Su=(i,e,t)=>{const n=ta(i.loc);return n.field===e&&(n.sub===null||n.sub===t)};function Px({store:i,feas:e,margin:t}){const[n,r]=xt({}),[s,o]=xt({}),a=i.doc,c=a.keyframes,l=a.rig??"williams2007",h=(M,S,b,C)=>{const R=`${M}:${S}:${b??""}`,v=c[M],A=Cx(Za(v),S,b,C),{item:B,errors:D}=Rx(A,M,v),O=D.find(W=>Su(W,S,b));if(O){r(W=>({...W,[R]:{text:C,base:yu(Za(v),S,b)}})),o(W=>({...W,[R]:O}));return}o(W=>{const j={...W};return delete j[R],j}),r(W=>({...W,[R]:{text:C,base:yu(Za(B),S,b)}})),i.edit(W=>{W.keyframes[M]=B},`cell:${R}`)},d=(M,S,b)=>{const C=`${M}:${S}:${b??""}`;r(R=>{const v={...R};return delete v[C],v}),o(R=>{const v={...R};return delete v[C],v}),i.history.seal()},f=(M,S,b,C,R,v="",A="")=>{const B=`${M}:${b}:${C??""}`,D=yu(S,b,C),O=n[B],W=O&&O.base===D?O.text:D,j=R.some(Y=>Su(Y,b,C))||!!s[B],F=`keyframes[${M}].${b}${C===null?"":`[${C}]`}`;return T("td",{children:T("input",{type:"text",inputMode:"decimal","aria-label":F,"data-loc":F,value:W,placeholder:v,title:A||F,class:j?"invalid":"",onInput:Y=>h(M,b,C,Y.target.value),onBlur:()=>d(M,b,C),onFocus:()=>i.select(M)})})},p=(M,S)=>{i.edit(b=>{const C=M===null?b.keyframes.length-1:M,R=oc(b.keyframes,C),v=S?ai(S):{pose:[R[0]+.1,R[1],R[2],R[3],R[4],R[5]].map(A=>Math.round(A*1e4)/1e4)};b.keyframes.splice(C+1,0,v)}),i.select(M===null?i.doc.keyframes.length-1:M+1)},m=(M,S)=>{const b=M+S;b<0||b>=c.length||(i.edit(C=>{const[R]=C.keyframes.splice(M,1);C.keyframes.splice(b,0,R)}),i.select(b))},E=M=>{c.length<=1||(i.edit(S=>{S.keyframes.splice(M,1)}),i.select(Math.min(M,i.doc.keyframes.length-1)))},g=i.selected,_=[];return c.forEach((M,S)=>{const b=Za(M),C=i.errorsAt(S),v=[...Object.entries(s).filter(([D])=>D.startsWith(`${S}:`)).map(([,D])=>D),...C],A=`${g===S?"sel":""}`,B=T("td",{class:"row",style:{flexWrap:"nowrap",gap:"2px"},children:[T("button",{class:"small",title:"Move up (Alt+↑)","aria-label":`move keyframe ${S} up`,onClick:D=>{D.stopPropagation(),m(S,-1)},disabled:S===0,children:"↑"}),T("button",{class:"small",title:"Move down (Alt+↓)","aria-label":`move keyframe ${S} down`,onClick:D=>{D.stopPropagation(),m(S,1)},disabled:S===c.length-1,children:"↓"}),T("button",{class:"small",title:"Duplicate below","aria-label":`duplicate keyframe ${S}`,onClick:D=>{D.stopPropagation(),p(S,M)},children:"+"}),T("button",{class:"small danger",title:"Delete (Del)","aria-label":`delete keyframe ${S}`,onClick:D=>{D.stopPropagation(),E(S)},disabled:c.length<=1,children:"×"})]});if(tn(M)){const D=b;_.push(T("tr",{class:`${A} sub`,"data-index":S,onClick:()=>i.select(S),children:[T("td",{class:"idx",title:"canned motion: sines about the pose where it starts",children:[T("span",{class:"kind",children:"SINE"})," ",S]}),Ho.map((O,W)=>f(S,D,"amplitude",W,v,"0",`amplitude ${O} (${W<3?"m":"deg"})`)),f(S,D,"duration",null,v,"s","duration [s]"),f(S,D,"ramp",null,v,"1","fade-in and fade-out [s]"),T("td",{colSpan:2,class:"muted",style:{fontSize:"11px"},children:"amp · dur · ramp"}),B]},`m${S}`),T("tr",{class:`${A} sub`,"data-index":S,onClick:()=>i.select(S),children:[T("td",{class:"idx muted",children:"ω"}),Ho.map((O,W)=>f(S,D,"omega_rad_s",W,v,"0",`angular frequency ${O} [rad/s]`)),T("td",{colSpan:5,class:"muted",style:{fontSize:"11px",textAlign:"left"},children:"rad/s"})]},`mw${S}`),T("tr",{class:A,"data-index":S,onClick:()=>i.select(S),children:[T("td",{class:"idx muted",children:"φ"}),Ho.map((O,W)=>f(S,D,"phase_deg",W,v,"0",`phase ${O} [deg]`)),T("td",{colSpan:5,class:"muted",style:{fontSize:"11px",textAlign:"left"},children:"deg"})]},`mp${S}`))}else{const D=b,O=e.get(l,M.pose,t),W=O==="pending"||!O?"dot":O.feasible?"dot ok":"dot bad",j=O==="pending"||!O?"checking the static tension margin…":O.feasible?`statically feasible: margin ${O.margin.toFixed(0)} N`:`outside the feasible workspace: margin ${Number.isFinite(O.margin)?O.margin.toFixed(0):"?"} N (needs ${t} N)`;_.push(T("tr",{class:A,"data-index":S,onClick:()=>i.select(S),children:[T("td",{class:"idx",children:[T("span",{class:W,title:j,"data-feasible":O==="pending"||!O?"":String(O.feasible)})," ",S]}),Ho.map((F,Y)=>f(S,D,"pose",Y,v,"",`${F} [${Y<3?"m":"deg"}]`)),f(S,D,"t",null,v,"—","absolute ride time wanted here [s] (empty: planned)"),f(S,D,"hold",null,v,"0","seconds at rest here"),T("td",{children:T("input",{type:"checkbox","aria-label":`keyframes[${S}].stop`,checked:D.stop,title:"come to rest here",onChange:F=>i.edit(Y=>{const ie=Y.keyframes[S];F.target.checked?ie.stop=!0:delete ie.stop})})}),T("td",{children:T("select",{"aria-label":`keyframes[${S}].interpolation`,value:D.interpolation,class:v.some(F=>Su(F,"interpolation",null))?"invalid":"",onChange:F=>i.edit(Y=>{const ie=Y.keyframes[S];F.target.value==="ptp"?ie.interpolation="ptp":delete ie.interpolation}),children:[T("option",{value:"spline",children:"spline"}),T("option",{value:"ptp",children:"ptp"})]})}),B]},`k${S}`))}for(const D of v)_.push(T("tr",{class:"err-line","data-error-index":S,children:T("td",{colSpan:13,role:"alert",children:[D.loc,": ",D.msg]})},`e${S}:${D.loc}:${D.msg}`))}),T("div",{class:"col",style:{display:"flex",flexDirection:"column",minHeight:0,flex:1},children:[T("div",{class:"row",style:{marginBottom:"6px"},children:[T("button",{class:"small",onClick:()=>p(g),title:"New keyframe after the selected one (N)",children:"+ Keyframe"}),T("select",{class:"small","aria-label":"Insert a canned motion",value:"",onChange:M=>{const S=tp.find(b=>b.name===M.target.value);S&&p(g,S.motion)},children:[T("option",{value:"",children:"+ Canned motion…"}),tp.map(M=>T("option",{value:M.name,children:M.name},M.name))]}),T("span",{class:"spacer"}),T("span",{class:"muted",children:[c.length," item",c.length===1?"":"s"," · pose x y z [m], α β γ [deg] (Z-Y-X)"]})]}),T("div",{class:"scroll",children:T("table",{class:"kf","aria-label":"Keyframes",children:[T("thead",{children:T("tr",{children:[T("th",{children:"#"}),Ho.map((M,S)=>T("th",{children:[M," ",S<3?"m":"°"]},M)),T("th",{children:"t s"}),T("th",{children:"hold s"}),T("th",{children:"stop"}),T("th",{children:"interp."}),T("th",{})]})}),T("tbody",{children:_})]})})]})}const Lx=!0,Pn="u-",Dx="uplot",Ix=Pn+"hz",Nx=Pn+"vt",Ux=Pn+"title",Ox=Pn+"wrap",Fx=Pn+"under",kx=Pn+"over",Bx=Pn+"axis",vs=Pn+"off",zx=Pn+"select",Hx=Pn+"cursor-x",Gx=Pn+"cursor-y",Vx=Pn+"cursor-pt",Wx=Pn+"legend",Xx=Pn+"live",Yx=Pn+"inline",qx=Pn+"series",$x=Pn+"marker",Rp=Pn+"label",Zx=Pn+"value",ia="width",ra="height",Go="top",Cp="bottom",Gs="left",Mu="right",kf="#000",Pp=kf+"0",bu="mousemove",Lp="mousedown",Eu="mouseup",Dp="mouseenter",Ip="mouseleave",Np="dblclick",Kx="resize",Jx="scroll",Up="change",cc="dppxchange",Bf="--",Ro=typeof window<"u",Rh=Ro?document:null,po=Ro?window:null,jx=Ro?navigator:null;let Pt,Ka;function Ch(){let i=devicePixelRatio;Pt!=i&&(Pt=i,Ka&&Lh(Up,Ka,Ch),Ka=matchMedia(`(min-resolution: ${Pt-.001}dppx) and (max-resolution: ${Pt+.001}dppx)`),ys(Up,Ka,Ch),po.dispatchEvent(new CustomEvent(cc)))}function vi(i,e){if(e!=null){let t=i.classList;!t.contains(e)&&t.add(e)}}function Ph(i,e){let t=i.classList;t.contains(e)&&t.remove(e)}function jt(i,e,t){i.style[e]=t+"px"}function Bi(i,e,t,n){let r=Rh.createElement(i);return e!=null&&vi(r,e),t?.insertBefore(r,n),r}function wi(i,e){return Bi("div",i,e)}const Op=new WeakMap;function ji(i,e,t,n,r){let s="translate("+e+"px,"+t+"px)",o=Op.get(i);s!=o&&(i.style.transform=s,Op.set(i,s),e<0||t<0||e>n||t>r?vi(i,vs):Ph(i,vs))}const Fp=new WeakMap;function kp(i,e,t){let n=e+t,r=Fp.get(i);n!=r&&(Fp.set(i,n),i.style.background=e,i.style.borderColor=t)}const Bp=new WeakMap;function zp(i,e,t,n){let r=e+""+t,s=Bp.get(i);r!=s&&(Bp.set(i,r),i.style.height=t+"px",i.style.width=e+"px",i.style.marginLeft=n?-e/2+"px":0,i.style.marginTop=n?-t/2+"px":0)}const zf={passive:!0},Qx={...zf,capture:!0};function ys(i,e,t,n){e.addEventListener(i,t,n?Qx:zf)}function Lh(i,e,t,n){e.removeEventListener(i,t,zf)}Ro&&Ch();function zi(i,e,t,n){let r;t=t||0,n=n||e.length-1;let s=n<=2147483647;for(;n-t>1;)r=s?t+n>>1:yi((t+n)/2),e[r]<i?t=r:n=r;return i-e[t]<=e[n]-i?t:n}function I0(i){return(t,n,r)=>{let s=-1,o=-1;for(let a=n;a<=r;a++)if(i(t[a])){s=a;break}for(let a=r;a>=n;a--)if(i(t[a])){o=a;break}return[s,o]}}const N0=i=>i!=null,U0=i=>i!=null&&i>0,Ac=I0(N0),ey=I0(U0);function ty(i,e,t,n=0,r=!1){let s=r?ey:Ac,o=r?U0:N0;[e,t]=s(i,e,t);let a=i[e],c=i[e];if(e>-1)if(n==1)a=i[e],c=i[t];else if(n==-1)a=i[t],c=i[e];else for(let l=e;l<=t;l++){let h=i[l];o(h)&&(h<a?a=h:h>c&&(c=h))}return[a??Ht,c??-Ht]}function Tc(i,e,t,n){let r=Vp(i),s=Vp(e);i==e&&(r==-1?(i*=t,e/=t):(i/=t,e*=t));let o=t==10?Ar:O0,a=r==1?yi:Ti,c=s==1?Ti:yi,l=a(o(Tn(i))),h=c(o(Tn(e))),d=xo(t,l),f=xo(t,h);return t==10&&(l<0&&(d=Gt(d,-l)),h<0&&(f=Gt(f,-h))),n||t==2?(i=d*r,e=f*s):(i=z0(i,d),e=Rc(e,f)),[i,e]}function Hf(i,e,t,n){let r=Tc(i,e,t,n);return i==0&&(r[0]=0),e==0&&(r[1]=0),r}const Gf=.1,Hp={mode:3,pad:Gf},da={pad:0,soft:null,mode:0},ny={min:da,max:da};function uc(i,e,t,n){return Cc(t)?Gp(i,e,t):(da.pad=t,da.soft=n?0:null,da.mode=n?3:0,Gp(i,e,ny))}function At(i,e){return i??e}function iy(i,e,t){for(e=At(e,0),t=At(t,i.length-1);e<=t;){if(i[e]!=null)return!0;e++}return!1}function Gp(i,e,t){let n=t.min,r=t.max,s=At(n.pad,0),o=At(r.pad,0),a=At(n.hard,-Ht),c=At(r.hard,Ht),l=At(n.soft,Ht),h=At(r.soft,-Ht),d=At(n.mode,0),f=At(r.mode,0),p=e-i,m=Ar(p),E=ni(Tn(i),Tn(e)),g=Ar(E),_=Tn(g-m);(p<1e-24||_>10)&&(p=0,(i==0||e==0)&&(p=1e-24,d==2&&l!=Ht&&(s=0),f==2&&h!=-Ht&&(o=0)));let M=p||E||1e3,S=Ar(M),b=xo(10,yi(S)),C=M*(p==0?i==0?.1:1:s),R=Gt(z0(i-C,b/10),24),v=i>=l&&(d==1||d==3&&R<=l||d==2&&R>=l)?l:Ht,A=ni(a,R<v&&i>=v?v:Gi(v,R)),B=M*(p==0?e==0?.1:1:o),D=Gt(Rc(e+B,b/10),24),O=e<=h&&(f==1||f==3&&D>=h||f==2&&D<=h)?h:-Ht,W=Gi(c,D>O&&e<=O?O:ni(O,D));return A==W&&A==0&&(W=100),[A,W]}const ry=new Intl.NumberFormat(Ro?jx.language:"en-US"),Vf=i=>ry.format(i),Si=Math,Xl=Si.PI,Tn=Si.abs,yi=Si.floor,An=Si.round,Ti=Si.ceil,Gi=Si.min,ni=Si.max,xo=Si.pow,Vp=Si.sign,Ar=Si.log10,O0=Si.log2,sy=(i,e=1)=>Si.sinh(i)*e,wu=(i,e=1)=>Si.asinh(i/e),Ht=1/0;function Wp(i){return(Ar((i^i>>31)-(i>>31))|0)+1}function Dh(i,e,t){return Gi(ni(i,e),t)}function F0(i){return typeof i=="function"}function vt(i){return F0(i)?i:()=>i}const oy=()=>{},k0=i=>i,B0=(i,e)=>e,ay=i=>null,Xp=i=>!0,Yp=(i,e)=>i==e,ly=/\.\d*?(?=9{6,}|0{6,})/gm,bs=i=>{if(G0(i)||ts.has(i))return i;const e=`${i}`,t=e.match(ly);if(t==null)return i;let n=t[0].length-1;if(e.indexOf("e-")!=-1){let[r,s]=e.split("e");return+`${bs(r)}e${s}`}return Gt(i,n)};function ms(i,e){return bs(Gt(bs(i/e))*e)}function Rc(i,e){return bs(Ti(bs(i/e))*e)}function z0(i,e){return bs(yi(bs(i/e))*e)}function Gt(i,e=0){if(G0(i))return i;let t=10**e,n=i*t*(1+Number.EPSILON);return An(n)/t}const ts=new Map;function H0(i){return((""+i).split(".")[1]||"").length}function ba(i,e,t,n){let r=[],s=n.map(H0);for(let o=e;o<t;o++){let a=Tn(o),c=Gt(xo(i,o),a);for(let l=0;l<n.length;l++){let h=i==10?+`${n[l]}e${o}`:n[l]*c,d=(o>=0?0:a)+(o>=s[l]?0:s[l]),f=i==10?h:Gt(h,d);r.push(f),ts.set(f,d)}}return r}const pa={},Wf=[],yo=[null,null],$r=Array.isArray,G0=Number.isInteger,cy=i=>i===void 0;function qp(i){return typeof i=="string"}function Cc(i){let e=!1;if(i!=null){let t=i.constructor;e=t==null||t==Object}return e}function uy(i){return i!=null&&typeof i=="object"}const hy=Object.getPrototypeOf(Uint8Array),V0="__proto__";function So(i,e=Cc){let t;if($r(i)){let n=i.find(r=>r!=null);if($r(n)||e(n)){t=Array(i.length);for(let r=0;r<i.length;r++)t[r]=So(i[r],e)}else t=i.slice()}else if(i instanceof hy)t=i.slice();else if(e(i)){t={};for(let n in i)n!=V0&&(t[n]=So(i[n],e))}else t=i;return t}function bn(i){let e=arguments;for(let t=1;t<e.length;t++){let n=e[t];for(let r in n)r!=V0&&(Cc(i[r])?bn(i[r],So(n[r])):i[r]=So(n[r]))}return i}const fy=0,dy=1,py=2;function my(i,e,t){for(let n=0,r,s=-1;n<e.length;n++){let o=e[n];if(o>s){for(r=o-1;r>=0&&i[r]==null;)i[r--]=null;for(r=o+1;r<t&&i[r]==null;)i[s=r++]=null}}}function gy(i,e){if(xy(i)){let o=i[0].slice();for(let a=1;a<i.length;a++)o.push(...i[a].slice(1));return yy(o[0])||(o=vy(o)),o}let t=new Set;for(let o=0;o<i.length;o++){let c=i[o][0],l=c.length;for(let h=0;h<l;h++)t.add(c[h])}let n=[Array.from(t).sort((o,a)=>o-a)],r=n[0].length,s=new Map;for(let o=0;o<r;o++)s.set(n[0][o],o);for(let o=0;o<i.length;o++){let a=i[o],c=a[0];for(let l=1;l<a.length;l++){let h=a[l],d=Array(r).fill(void 0),f=e?e[o][l]:dy,p=[];for(let m=0;m<h.length;m++){let E=h[m],g=s.get(c[m]);E===null?f!=fy&&(d[g]=E,f==py&&p.push(g)):d[g]=E}my(d,p,r),n.push(d)}}return n}const _y=typeof queueMicrotask>"u"?i=>Promise.resolve().then(i):queueMicrotask;function vy(i){let e=i[0],t=e.length,n=Array(t);for(let s=0;s<n.length;s++)n[s]=s;n.sort((s,o)=>e[s]-e[o]);let r=[];for(let s=0;s<i.length;s++){let o=i[s],a=Array(t);for(let c=0;c<t;c++)a[c]=o[n[c]];r.push(a)}return r}function xy(i){let e=i[0][0],t=e.length;for(let n=1;n<i.length;n++){let r=i[n][0];if(r.length!=t)return!1;if(r!=e){for(let s=0;s<t;s++)if(r[s]!=e[s])return!1}}return!0}function yy(i,e=100){const t=i.length;if(t<=1)return!0;let n=0,r=t-1;for(;n<=r&&i[n]==null;)n++;for(;r>=n&&i[r]==null;)r--;if(r<=n)return!0;const s=ni(1,yi((r-n+1)/e));for(let o=i[n],a=n+s;a<=r;a+=s){const c=i[a];if(c!=null){if(c<=o)return!1;o=c}}return!0}const W0=["January","February","March","April","May","June","July","August","September","October","November","December"],X0=["Sunday","Monday","Tuesday","Wednesday","Thursday","Friday","Saturday"];function Y0(i){return i.slice(0,3)}const Sy=X0.map(Y0),My=W0.map(Y0),by={MMMM:W0,MMM:My,WWWW:X0,WWW:Sy};function Vo(i){return(i<10?"0":"")+i}function Ey(i){return(i<10?"00":i<100?"0":"")+i}const wy={YYYY:i=>i.getFullYear(),YY:i=>(i.getFullYear()+"").slice(2),MMMM:(i,e)=>e.MMMM[i.getMonth()],MMM:(i,e)=>e.MMM[i.getMonth()],MM:i=>Vo(i.getMonth()+1),M:i=>i.getMonth()+1,DD:i=>Vo(i.getDate()),D:i=>i.getDate(),WWWW:(i,e)=>e.WWWW[i.getDay()],WWW:(i,e)=>e.WWW[i.getDay()],HH:i=>Vo(i.getHours()),H:i=>i.getHours(),h:i=>{let e=i.getHours();return e==0?12:e>12?e-12:e},AA:i=>i.getHours()>=12?"PM":"AM",aa:i=>i.getHours()>=12?"pm":"am",a:i=>i.getHours()>=12?"p":"a",mm:i=>Vo(i.getMinutes()),m:i=>i.getMinutes(),ss:i=>Vo(i.getSeconds()),s:i=>i.getSeconds(),fff:i=>Ey(i.getMilliseconds())};function Xf(i,e){e=e||by;let t=[],n=/\{([a-z]+)\}|[^{]+/gi,r;for(;r=n.exec(i);)t.push(r[0][0]=="{"?wy[r[1]]:r[0]);return s=>{let o="";for(let a=0;a<t.length;a++)o+=typeof t[a]=="string"?t[a]:t[a](s,e);return o}}const Ay=new Intl.DateTimeFormat().resolvedOptions().timeZone;function Ty(i,e){let t;return e=="UTC"||e=="Etc/UTC"?t=new Date(+i+i.getTimezoneOffset()*6e4):e==Ay?t=i:(t=new Date(i.toLocaleString("en-US",{timeZone:e})),t.setMilliseconds(i.getMilliseconds())),t}const q0=i=>i%1==0,hc=[1,2,2.5,5],Ry=ba(10,-32,0,hc),$0=ba(10,0,32,hc),Cy=$0.filter(q0),gs=Ry.concat($0),Yf=`
`,Z0="{YYYY}",$p=Yf+Z0,K0="{M}/{D}",sa=Yf+K0,Ja=sa+"/{YY}",J0="{aa}",Py="{h}:{mm}",ao=Py+J0,Zp=Yf+ao,Kp=":{ss}",Dt=null;function j0(i){let e=i*1e3,t=e*60,n=t*60,r=n*24,s=r*30,o=r*365,c=(i==1?ba(10,0,3,hc).filter(q0):ba(10,-3,0,hc)).concat([e,e*5,e*10,e*15,e*30,t,t*5,t*10,t*15,t*30,n,n*2,n*3,n*4,n*6,n*8,n*12,r,r*2,r*3,r*4,r*5,r*6,r*7,r*8,r*9,r*10,r*15,s,s*2,s*3,s*4,s*6,o,o*2,o*5,o*10,o*25,o*50,o*100]);const l=[[o,Z0,Dt,Dt,Dt,Dt,Dt,Dt,1],[r*28,"{MMM}",$p,Dt,Dt,Dt,Dt,Dt,1],[r,K0,$p,Dt,Dt,Dt,Dt,Dt,1],[n,"{h}"+J0,Ja,Dt,sa,Dt,Dt,Dt,1],[t,ao,Ja,Dt,sa,Dt,Dt,Dt,1],[e,Kp,Ja+" "+ao,Dt,sa+" "+ao,Dt,Zp,Dt,1],[i,Kp+".{fff}",Ja+" "+ao,Dt,sa+" "+ao,Dt,Zp,Dt,1]];function h(d){return(f,p,m,E,g,_)=>{let M=[],S=g>=o,b=g>=s&&g<o,C=d(m),R=Gt(C*i,3),v=Au(C.getFullYear(),S?0:C.getMonth(),b||S?1:C.getDate()),A=Gt(v*i,3);if(b||S){let B=b?g/s:0,D=S?g/o:0,O=R==A?R:Gt(Au(v.getFullYear()+D,v.getMonth()+B,1)*i,3),W=new Date(An(O/i)),j=W.getFullYear(),F=W.getMonth();for(let Y=0;O<=E;Y++){let ie=Au(j+D*Y,F+B*Y,1),$=ie-d(Gt(ie*i,3));O=Gt((+ie+$)*i,3),O<=E&&M.push(O)}}else{let B=g>=r?r:g,D=yi(m)-yi(R),O=A+D+Rc(R-A,B);M.push(O);let W=d(O),j=W.getHours()+W.getMinutes()/t+W.getSeconds()/n,F=g/n,Y=f.axes[p]._space,ie=_/Y;for(;O=Gt(O+g,i==1?0:3),!(O>E);)if(F>1){let $=yi(Gt(j+F,6))%24,K=d(O).getHours()-$;K>1&&(K=-1),O-=K*n,j=(j+F)%24;let se=M[M.length-1];Gt((O-se)/g,3)*ie>=.7&&M.push(O)}else M.push(O)}return M}}return[c,l,h]}const[Ly,Dy,Iy]=j0(1),[Ny,Uy,Oy]=j0(.001);ba(2,-53,53,[1]);function Jp(i,e){return i.map(t=>t.map((n,r)=>r==0||r==8||n==null?n:e(r==1||t[8]==0?n:t[1]+n)))}function jp(i,e){return(t,n,r,s,o)=>{let a=e.find(m=>o>=m[0])||e[e.length-1],c,l,h,d,f,p;return n.map(m=>{let E=i(m),g=E.getFullYear(),_=E.getMonth(),M=E.getDate(),S=E.getHours(),b=E.getMinutes(),C=E.getSeconds(),R=g!=c&&a[2]||_!=l&&a[3]||M!=h&&a[4]||S!=d&&a[5]||b!=f&&a[6]||C!=p&&a[7]||a[1];return c=g,l=_,h=M,d=S,f=b,p=C,R(E)})}}function Fy(i,e){let t=Xf(e);return(n,r,s,o,a)=>r.map(c=>t(i(c)))}function Au(i,e,t){return new Date(i,e,t)}function Qp(i,e){return e(i)}const ky="{YYYY}-{MM}-{DD} {h}:{mm}{aa}";function em(i,e){return(t,n,r,s)=>s==null?Bf:e(i(n))}function By(i,e){let t=i.series[e];return t.width?t.stroke(i,e):t.points.width?t.points.stroke(i,e):null}function zy(i,e){return i.series[e].fill(i,e)}const Hy={show:!0,live:!0,isolate:!1,mount:oy,markers:{show:!0,width:2,stroke:By,fill:zy,dash:"solid"},idx:null,idxs:null,values:[]};function Gy(i,e){let t=i.cursor.points,n=wi(),r=t.size(i,e);jt(n,ia,r),jt(n,ra,r);let s=r/-2;jt(n,"marginLeft",s),jt(n,"marginTop",s);let o=t.width(i,e,r);return o&&jt(n,"borderWidth",o),n}function Vy(i,e){let t=i.series[e].points;return t._fill||t._stroke}function Wy(i,e){let t=i.series[e].points;return t._stroke||t._fill}function Xy(i,e){return i.series[e].points.size}const Tu=[0,0];function Yy(i,e,t){return Tu[0]=e,Tu[1]=t,Tu}function ja(i,e,t,n=!0){return r=>{r.button==0&&(!n||r.target==e)&&t(r)}}function Ru(i,e,t,n=!0){return r=>{(!n||r.target==e)&&t(r)}}const qy={show:!0,x:!0,y:!0,lock:!1,move:Yy,points:{one:!1,show:Gy,size:Xy,width:0,stroke:Wy,fill:Vy},bind:{mousedown:ja,mouseup:ja,click:ja,dblclick:ja,mousemove:Ru,mouseleave:Ru,mouseenter:Ru},drag:{setScale:!0,x:!0,y:!1,dist:0,uni:null,click:(i,e)=>{e.stopPropagation(),e.stopImmediatePropagation()},_x:!1,_y:!1},focus:{dist:(i,e,t,n,r)=>n-r,prox:-1,bias:0},hover:{skip:[void 0],prox:null,bias:0},left:-10,top:-10,idx:null,dataIdx:null,idxs:null,event:null},Q0={show:!0,stroke:"rgba(0,0,0,0.07)",width:2},qf=bn({},Q0,{filter:B0}),e_=bn({},qf,{size:10}),t_=bn({},Q0,{show:!1}),$f='12px system-ui, -apple-system, "Segoe UI", Roboto, "Helvetica Neue", Arial, "Noto Sans", sans-serif, "Apple Color Emoji", "Segoe UI Emoji", "Segoe UI Symbol", "Noto Color Emoji"',n_="bold "+$f,i_=1.5,tm={show:!0,scale:"x",stroke:kf,space:50,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:n_,side:2,grid:qf,ticks:e_,border:t_,font:$f,lineGap:i_,rotate:0},$y="Value",Zy="Time",nm={show:!0,scale:"x",auto:!1,sorted:1,min:Ht,max:-Ht,idxs:[]};function Ky(i,e,t,n,r){return e.map(s=>s==null?"":Vf(s))}function Jy(i,e,t,n,r,s,o){let a=[],c=ts.get(r)||0;t=o?t:Gt(Rc(t,r),c);for(let l=t;l<=n;l=Gt(l+r,c))a.push(Object.is(l,-0)?0:l);return a}function Ih(i,e,t,n,r,s,o){const a=[],c=i.scales[i.axes[e].scale].log,l=c==10?Ar:O0,h=yi(l(t));r=xo(c,h),c==10&&(r=gs[zi(r,gs)]);let d=t,f=r*c;c==10&&(f=gs[zi(f,gs)]);do a.push(d),d=d+r,c==10&&!ts.has(d)&&(d=Gt(d,ts.get(r))),d>=f&&(r=d,f=r*c,c==10&&(f=gs[zi(f,gs)]));while(d<=n);return a}function jy(i,e,t,n,r,s,o){let c=i.scales[i.axes[e].scale].asinh,l=n>c?Ih(i,e,ni(c,t),n,r):[c],h=n>=0&&t<=0?[0]:[];return(t<-c?Ih(i,e,ni(c,-n),-t,r):[c]).reverse().map(f=>-f).concat(h,l)}const r_=/./,Qy=/[12357]/,eS=/[125]/,im=/1/,Nh=(i,e,t,n)=>i.map((r,s)=>e==4&&r==0||s%n==0&&t.test(r.toExponential()[r<0?1:0])?r:null);function tS(i,e,t,n,r){let s=i.axes[t],o=s.scale,a=i.scales[o],c=i.valToPos,l=s._space,h=c(10,o),d=c(9,o)-h>=l?r_:c(7,o)-h>=l?Qy:c(5,o)-h>=l?eS:im;if(d==im){let f=Tn(c(1,o)-h);if(f<l)return Nh(e.slice().reverse(),a.distr,d,Ti(l/f)).reverse()}return Nh(e,a.distr,d,1)}function nS(i,e,t,n,r){let s=i.axes[t],o=s.scale,a=s._space,c=i.valToPos,l=Tn(c(1,o)-c(2,o));return l<a?Nh(e.slice().reverse(),3,r_,Ti(a/l)).reverse():e}function iS(i,e,t,n){return n==null?Bf:e==null?"":Vf(e)}const rm={show:!0,scale:"y",stroke:kf,space:30,gap:5,alignTo:1,size:50,labelGap:0,labelSize:30,labelFont:n_,side:3,grid:qf,ticks:e_,border:t_,font:$f,lineGap:i_,rotate:0};function rS(i,e){let t=3+(i||1)*2;return Gt(t*e,3)}function sS(i,e){let{scale:t,idxs:n}=i.series[0],r=i._data[0],s=i.valToPos(r[n[0]],t,!0),o=i.valToPos(r[n[1]],t,!0),a=Tn(o-s),c=i.series[e],l=a/(c.points.space*Pt);return n[1]-n[0]<=l}const sm={scale:null,auto:!0,sorted:0,min:Ht,max:-Ht},s_=(i,e,t,n,r)=>r,om={show:!0,auto:!0,sorted:0,gaps:s_,alpha:1,facets:[bn({},sm,{scale:"x"}),bn({},sm,{scale:"y"})]},am={scale:"y",auto:!0,sorted:0,show:!0,spanGaps:!1,gaps:s_,alpha:1,points:{show:sS,filter:null},values:null,min:Ht,max:-Ht,idxs:[],path:null,clip:null};function oS(i,e,t,n,r){return t/10}const o_={time:Lx,auto:!0,distr:1,log:10,asinh:1,min:null,max:null,dir:1,ori:0},aS=bn({},o_,{time:!1,ori:1}),lm={};function a_(i,e){let t=lm[i];return t||(t={key:i,plots:[],sub(n){t.plots.push(n)},unsub(n){t.plots=t.plots.filter(r=>r!=n)},pub(n,r,s,o,a,c,l){for(let h=0;h<t.plots.length;h++)t.plots[h]!=r&&t.plots[h].pub(n,r,s,o,a,c,l)}},i!=null&&(lm[i]=t)),t}const Mo=1,Uh=2;function Rs(i,e,t){const n=i.mode,r=i.series[e],s=n==2?i._data[e]:i._data,o=i.scales,a=i.bbox;let c=s[0],l=n==2?s[1]:s[e],h=n==2?o[r.facets[0].scale]:o[i.series[0].scale],d=n==2?o[r.facets[1].scale]:o[r.scale],f=a.left,p=a.top,m=a.width,E=a.height,g=i.valToPosH,_=i.valToPosV;return h.ori==0?t(r,c,l,h,d,g,_,f,p,m,E,Lc,Co,Ic,c_,h_):t(r,c,l,h,d,_,g,p,f,E,m,Dc,Po,Jf,u_,f_)}function Zf(i,e){let t=0,n=0,r=At(i.bands,Wf);for(let s=0;s<r.length;s++){let o=r[s];o.series[0]==e?t=o.dir:o.series[1]==e&&(o.dir==1?n|=1:n|=2)}return[t,n==1?-1:n==2?1:n==3?2:0]}function lS(i,e,t,n,r){let s=i.mode,o=i.series[e],a=s==2?o.facets[1].scale:o.scale,c=i.scales[a];return r==-1?c.min:r==1?c.max:c.distr==3?c.dir==1?c.min:c.max:0}function Tr(i,e,t,n,r,s){return Rs(i,e,(o,a,c,l,h,d,f,p,m,E,g)=>{let _=o.pxRound;const M=l.dir*(l.ori==0?1:-1),S=l.ori==0?Co:Po;let b,C;M==1?(b=t,C=n):(b=n,C=t);let R=_(d(a[b],l,E,p)),v=_(f(c[b],h,g,m)),A=_(d(a[C],l,E,p)),B=_(f(s==1?h.max:h.min,h,g,m)),D=new Path2D(r);return S(D,A,B),S(D,R,B),S(D,R,v),D})}function Pc(i,e,t,n,r,s){let o=null;if(i.length>0){o=new Path2D;const a=e==0?Ic:Jf;let c=t;for(let d=0;d<i.length;d++){let f=i[d];if(f[1]>f[0]){let p=f[0]-c;p>0&&a(o,c,n,p,n+s),c=f[1]}}let l=t+r-c,h=10;l>0&&a(o,c,n-h/2,l,n+s+h)}return o}function cS(i,e,t){let n=i[i.length-1];n&&n[0]==e?n[1]=t:i.push([e,t])}function Kf(i,e,t,n,r,s,o){let a=[],c=i.length;for(let l=r==1?t:n;l>=t&&l<=n;l+=r)if(e[l]===null){let d=l,f=l;if(r==1)for(;++l<=n&&e[l]===null;)f=l;else for(;--l>=t&&e[l]===null;)f=l;let p=s(i[d]),m=f==d?p:s(i[f]),E=d-r;p=o<=0&&E>=0&&E<c?s(i[E]):p;let _=f+r;m=o>=0&&_>=0&&_<c?s(i[_]):m,m>=p&&a.push([p,m])}return a}function cm(i){return i==0?k0:i==1?An:e=>ms(e,i)}function l_(i){let e=i==0?Lc:Dc,t=i==0?(r,s,o,a,c,l)=>{r.arcTo(s,o,a,c,l)}:(r,s,o,a,c,l)=>{r.arcTo(o,s,c,a,l)},n=i==0?(r,s,o,a,c)=>{r.rect(s,o,a,c)}:(r,s,o,a,c)=>{r.rect(o,s,c,a)};return(r,s,o,a,c,l=0,h=0)=>{l==0&&h==0?n(r,s,o,a,c):(l=Gi(l,a/2,c/2),h=Gi(h,a/2,c/2),e(r,s+l,o),t(r,s+a,o,s+a,o+c,l),t(r,s+a,o+c,s,o+c,h),t(r,s,o+c,s,o,h),t(r,s,o,s+a,o,l),r.closePath())}}const Lc=(i,e,t)=>{i.moveTo(e,t)},Dc=(i,e,t)=>{i.moveTo(t,e)},Co=(i,e,t)=>{i.lineTo(e,t)},Po=(i,e,t)=>{i.lineTo(t,e)},Ic=l_(0),Jf=l_(1),c_=(i,e,t,n,r,s)=>{i.arc(e,t,n,r,s)},u_=(i,e,t,n,r,s)=>{i.arc(t,e,n,r,s)},h_=(i,e,t,n,r,s,o)=>{i.bezierCurveTo(e,t,n,r,s,o)},f_=(i,e,t,n,r,s,o)=>{i.bezierCurveTo(t,e,r,n,o,s)};function d_(i){return(e,t,n,r,s)=>Rs(e,t,(o,a,c,l,h,d,f,p,m,E,g)=>{let{pxRound:_,points:M}=o,S,b;l.ori==0?(S=Lc,b=c_):(S=Dc,b=u_);const C=Gt(M.width*Pt,3);let R=(M.size-M.width)/2*Pt,v=Gt(R*2,3),A=new Path2D,B=new Path2D,{left:D,top:O,width:W,height:j}=e.bbox;Ic(B,D-v,O-v,W+v*2,j+v*2);const F=Y=>{if(c[Y]!=null){let ie=_(d(a[Y],l,E,p)),$=_(f(c[Y],h,g,m));S(A,ie+R,$),b(A,ie,$,R,0,Xl*2)}};if(s)s.forEach(F);else for(let Y=n;Y<=r;Y++)F(Y);return{stroke:C>0?A:null,fill:A,clip:B,flags:Mo|Uh}})}function p_(i){return(e,t,n,r,s,o)=>{n!=r&&(s!=n&&o!=n&&i(e,t,n),s!=r&&o!=r&&i(e,t,r),i(e,t,o))}}const uS=p_(Co),hS=p_(Po);function m_(i){const e=At(i?.alignGaps,0);return(t,n,r,s)=>Rs(t,n,(o,a,c,l,h,d,f,p,m,E,g)=>{[r,s]=Ac(c,r,s);let _=o.pxRound,M=j=>_(d(j,l,E,p)),S=j=>_(f(j,h,g,m)),b,C;l.ori==0?(b=Co,C=uS):(b=Po,C=hS);const R=l.dir*(l.ori==0?1:-1),v={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:Mo},A=v.stroke;let B=!1;if(s-r>=E*4){let j=he=>t.posToVal(he,l.key,!0),F=null,Y=null,ie,$,re,ne=M(a[R==1?r:s]),K=M(a[r]),se=M(a[s]),de=j(R==1?K+1:se-1);for(let he=R==1?r:s;he>=r&&he<=s;he+=R){let ae=a[he],xe=(R==1?ae<de:ae>de)?ne:M(ae),me=c[he];xe==ne?me!=null?($=me,F==null?(b(A,xe,S($)),ie=F=Y=$):$<F?F=$:$>Y&&(Y=$)):me===null&&(B=!0):(F!=null&&C(A,ne,S(F),S(Y),S(ie),S($)),me!=null?($=me,b(A,xe,S($)),F=Y=ie=$):(F=Y=null,me===null&&(B=!0)),ne=xe,de=j(ne+R))}F!=null&&F!=Y&&re!=ne&&C(A,ne,S(F),S(Y),S(ie),S($))}else for(let j=R==1?r:s;j>=r&&j<=s;j+=R){let F=c[j];F===null?B=!0:F!=null&&b(A,M(a[j]),S(F))}let[O,W]=Zf(t,n);if(o.fill!=null||O!=0){let j=v.fill=new Path2D(A),F=o.fillTo(t,n,o.min,o.max,O),Y=S(F),ie=M(a[r]),$=M(a[s]);R==-1&&([$,ie]=[ie,$]),b(j,$,Y),b(j,ie,Y)}if(!o.spanGaps){let j=[];B&&j.push(...Kf(a,c,r,s,R,M,e)),v.gaps=j=o.gaps(t,n,r,s,j),v.clip=Pc(j,l.ori,p,m,E,g)}return W!=0&&(v.band=W==2?[Tr(t,n,r,s,A,-1),Tr(t,n,r,s,A,1)]:Tr(t,n,r,s,A,W)),v})}function fS(i){const e=At(i.align,1),t=At(i.ascDesc,!1),n=At(i.alignGaps,0),r=At(i.extend,!1);return(s,o,a,c)=>Rs(s,o,(l,h,d,f,p,m,E,g,_,M,S)=>{[a,c]=Ac(d,a,c);let b=l.pxRound,{left:C,width:R}=s.bbox,v=K=>b(m(K,f,M,g)),A=K=>b(E(K,p,S,_)),B=f.ori==0?Co:Po;const D={stroke:new Path2D,fill:null,clip:null,band:null,gaps:null,flags:Mo},O=D.stroke,W=f.dir*(f.ori==0?1:-1);let j=A(d[W==1?a:c]),F=v(h[W==1?a:c]),Y=F,ie=F;r&&e==-1&&(ie=C,B(O,ie,j)),B(O,F,j);for(let K=W==1?a:c;K>=a&&K<=c;K+=W){let se=d[K];if(se==null)continue;let de=v(h[K]),he=A(se);e==1?B(O,de,j):B(O,Y,he),B(O,de,he),j=he,Y=de}let $=Y;r&&e==1&&($=C+R,B(O,$,j));let[re,ne]=Zf(s,o);if(l.fill!=null||re!=0){let K=D.fill=new Path2D(O),se=l.fillTo(s,o,l.min,l.max,re),de=A(se);B(K,$,de),B(K,ie,de)}if(!l.spanGaps){let K=[];K.push(...Kf(h,d,a,c,W,v,n));let se=l.width*Pt/2,de=t||e==1?se:-se,he=t||e==-1?-se:se;K.forEach(ae=>{ae[0]+=de,ae[1]+=he}),D.gaps=K=l.gaps(s,o,a,c,K),D.clip=Pc(K,f.ori,g,_,M,S)}return ne!=0&&(D.band=ne==2?[Tr(s,o,a,c,O,-1),Tr(s,o,a,c,O,1)]:Tr(s,o,a,c,O,ne)),D})}function um(i,e,t,n,r,s,o=Ht){if(i.length>1){let a=null;for(let c=0,l=1/0;c<i.length;c++)if(e[c]!==void 0){if(a!=null){let h=Tn(i[c]-i[a]);h<l&&(l=h,o=Tn(t(i[c],n,r,s)-t(i[a],n,r,s)))}a=c}}return o}function dS(i){i=i||pa;const e=At(i.size,[.6,Ht,1]),t=i.align||0,n=i.gap||0;let r=i.radius;r=r==null?[0,0]:typeof r=="number"?[r,0]:r;const s=vt(r),o=1-e[0],a=At(e[1],Ht),c=At(e[2],1),l=At(i.disp,pa),h=At(i.each,p=>{}),{fill:d,stroke:f}=l;return(p,m,E,g)=>Rs(p,m,(_,M,S,b,C,R,v,A,B,D,O)=>{let W=_.pxRound,j=t,F=n*Pt,Y=a*Pt,ie=c*Pt,$,re;b.ori==0?[$,re]=s(p,m):[re,$]=s(p,m);const ne=b.dir*(b.ori==0?1:-1);let K=b.ori==0?Ic:Jf,se=b.ori==0?h:(Te,Ke,je,we,Mt,Oe,$e)=>{h(Te,Ke,je,Mt,we,$e,Oe)},de=At(p.bands,Wf).find(Te=>Te.series[0]==m),he=de!=null?de.dir:0,ae=_.fillTo(p,m,_.min,_.max,he),_e=W(v(ae,C,O,B)),xe,me,Me,ze=D,tt=W(_.width*Pt),ke=!1,rt=null,Ye=null,Je=null,Tt=null;d!=null&&(tt==0||f!=null)&&(ke=!0,rt=d.values(p,m,E,g),Ye=new Map,new Set(rt).forEach(Te=>{Te!=null&&Ye.set(Te,new Path2D)}),tt>0&&(Je=f.values(p,m,E,g),Tt=new Map,new Set(Je).forEach(Te=>{Te!=null&&Tt.set(Te,new Path2D)})));let{x0:Rt,size:It}=l;if(Rt!=null&&It!=null){j=1,M=Rt.values(p,m,E,g),Rt.unit==2&&(M=M.map(je=>p.posToVal(A+je*D,b.key,!0)));let Te=It.values(p,m,E,g);It.unit==2?me=Te[0]*D:me=R(Te[0],b,D,A)-R(0,b,D,A),ze=um(M,S,R,b,D,A,ze),Me=ze-me+F}else ze=um(M,S,R,b,D,A,ze),Me=ze*o+F,me=ze-Me;Me<1&&(Me=0),tt>=me/2&&(tt=0),Me<5&&(W=k0);let bt=Me>0,an=ze-Me-(bt?tt:0);me=W(Dh(an,ie,Y)),xe=(j==0?me/2:j==ne?0:me)-j*ne*((j==0?F/2:0)+(bt?tt/2:0));const ht={stroke:null,fill:null,clip:null,band:null,gaps:null,flags:0},Yt=ke?null:new Path2D;let Bt=null;if(de!=null)Bt=p.data[de.series[1]];else{let{y0:Te,y1:Ke}=l;Te!=null&&Ke!=null&&(S=Ke.values(p,m,E,g),Bt=Te.values(p,m,E,g))}let qt=$*me,X=re*me;for(let Te=ne==1?E:g;Te>=E&&Te<=g;Te+=ne){let Ke=S[Te];if(Ke==null)continue;if(Bt!=null){let x=Bt[Te]??0;if(Ke-x==0)continue;_e=v(x,C,O,B)}let je=b.distr!=2||l!=null?M[Te]:Te,we=R(je,b,D,A),Mt=v(At(Ke,ae),C,O,B),Oe=W(we-xe),$e=W(ni(Mt,_e)),u=W(Gi(Mt,_e)),y=$e-u;if(Ke!=null){let x=Ke<0?X:qt,N=Ke<0?qt:X;ke?(tt>0&&Je[Te]!=null&&K(Tt.get(Je[Te]),Oe,u+yi(tt/2),me,ni(0,y-tt),x,N),rt[Te]!=null&&K(Ye.get(rt[Te]),Oe,u+yi(tt/2),me,ni(0,y-tt),x,N)):K(Yt,Oe,u+yi(tt/2),me,ni(0,y-tt),x,N),se(p,m,Te,Oe-tt/2,u,me+tt,y)}}return tt>0?ht.stroke=ke?Tt:Yt:ke||(ht._fill=_.width==0?_._fill:_._stroke??_._fill,ht.width=0),ht.fill=ke?Ye:Yt,ht})}function pS(i,e){const t=At(e?.alignGaps,0);return(n,r,s,o)=>Rs(n,r,(a,c,l,h,d,f,p,m,E,g,_)=>{[s,o]=Ac(l,s,o);let M=a.pxRound,S=$=>M(f($,h,g,m)),b=$=>M(p($,d,_,E)),C,R,v;h.ori==0?(C=Lc,v=Co,R=h_):(C=Dc,v=Po,R=f_);const A=h.dir*(h.ori==0?1:-1);let B=S(c[A==1?s:o]),D=B,O=[],W=[];for(let $=A==1?s:o;$>=s&&$<=o;$+=A)if(l[$]!=null){let ne=c[$],K=S(ne);O.push(D=K),W.push(b(l[$]))}const j={stroke:i(O,W,C,v,R,M),fill:null,clip:null,band:null,gaps:null,flags:Mo},F=j.stroke;let[Y,ie]=Zf(n,r);if(a.fill!=null||Y!=0){let $=j.fill=new Path2D(F),re=a.fillTo(n,r,a.min,a.max,Y),ne=b(re);v($,D,ne),v($,B,ne)}if(!a.spanGaps){let $=[];$.push(...Kf(c,l,s,o,A,S,t)),j.gaps=$=a.gaps(n,r,s,o,$),j.clip=Pc($,h.ori,m,E,g,_)}return ie!=0&&(j.band=ie==2?[Tr(n,r,s,o,F,-1),Tr(n,r,s,o,F,1)]:Tr(n,r,s,o,F,ie)),j})}function mS(i){return pS(gS,i)}function gS(i,e,t,n,r,s){const o=i.length;if(o<2)return null;const a=new Path2D;if(t(a,i[0],e[0]),o==2)n(a,i[1],e[1]);else{let c=Array(o),l=Array(o-1),h=Array(o-1),d=Array(o-1);for(let f=0;f<o-1;f++)h[f]=e[f+1]-e[f],d[f]=i[f+1]-i[f],l[f]=h[f]/d[f];c[0]=l[0];for(let f=1;f<o-1;f++)l[f]===0||l[f-1]===0||l[f-1]>0!=l[f]>0?c[f]=0:(c[f]=3*(d[f-1]+d[f])/((2*d[f]+d[f-1])/l[f-1]+(d[f]+2*d[f-1])/l[f]),isFinite(c[f])||(c[f]=0));c[o-1]=l[o-2];for(let f=0;f<o-1;f++)r(a,i[f]+d[f]/3,e[f]+c[f]*d[f]/3,i[f+1]-d[f]/3,e[f+1]-c[f+1]*d[f]/3,i[f+1],e[f+1])}return a}const Oh=new Set;function hm(){for(let i of Oh)i.syncRect(!0)}Ro&&(ys(Kx,po,hm),ys(Jx,po,hm,!0),ys(cc,po,()=>{$n.pxRatio=Pt}));const _S=m_(),vS=d_();function fm(i,e,t,n){return(n?[i[0],i[1]].concat(i.slice(2)):[i[0]].concat(i.slice(1))).map((s,o)=>Fh(s,o,e,t))}function xS(i,e){return i.map((t,n)=>n==0?{}:bn({},e,t))}function Fh(i,e,t,n){return bn({},e==0?t:n,i)}function g_(i,e,t){return e==null?yo:[e,t]}const yS=g_;function SS(i,e,t){return e==null?yo:uc(e,t,Gf,!0)}function __(i,e,t,n){return e==null?yo:Tc(e,t,i.scales[n].log,!1)}const MS=__;function v_(i,e,t,n){return e==null?yo:Hf(e,t,i.scales[n].log,!1)}const bS=v_;function ES(i,e,t,n,r){let s=ni(Wp(i),Wp(e)),o=e-i,a=zi(r/n*o,t);do{let c=t[a],l=n*c/o;if(l>=r&&s+(c<5?ts.get(c):0)<=17)return[c,l]}while(++a<t.length);return[0,0]}function dm(i){let e,t;return i=i.replace(/(\d+)px/,(n,r)=>(e=An((t=+r)*Pt))+"px"),[i,e,t]}function wS(i){i.show&&[i.font,i.labelFont].forEach(e=>{let t=Gt(e[2]*Pt,1);e[0]=e[0].replace(/[0-9.]+px/,t+"px"),e[1]=t})}function $n(i,e,t){const n={mode:At(i.mode,1)},r=n.mode;function s(w,P,k,G){let ee=P.valToPct(w);return G+k*(P.dir==-1?1-ee:ee)}function o(w,P,k,G){let ee=P.valToPct(w);return G+k*(P.dir==-1?ee:1-ee)}function a(w,P,k,G){return P.ori==0?s(w,P,k,G):o(w,P,k,G)}n.valToPosH=s,n.valToPosV=o;let c=!1;n.status=0;const l=n.root=wi(Dx);if(i.id!=null&&(l.id=i.id),vi(l,i.class),i.title){let w=wi(Ux,l);w.textContent=i.title}const h=Bi("canvas"),d=n.ctx=h.getContext("2d"),f=wi(Ox,l);ys("click",f,w=>{w.target===m&&(Zt!=Os||Qt!=Fs)&&kn.click(n,w)},!0);const p=n.under=wi(Fx,f);f.appendChild(h);const m=n.over=wi(kx,f);i=So(i);const E=+At(i.pxAlign,1),g=cm(E);(i.plugins||[]).forEach(w=>{w.opts&&(i=w.opts(n,i)||i)});const _=i.ms||.001,M=n.series=r==1?fm(i.series||[],nm,am,!1):xS(i.series||[null],om),S=n.axes=fm(i.axes||[],tm,rm,!0),b=n.scales={},C=n.bands=i.bands||[];C.forEach(w=>{w.fill=vt(w.fill||null),w.dir=At(w.dir,-1)});const R=r==2?M[1].facets[0].scale:M[0].scale,v={axes:gr,series:pt},A=(i.drawOrder||["axes","series"]).map(w=>v[w]);function B(w){const P=w.distr==3?k=>Ar(k>0?k:w.clamp(n,k,w.min,w.max,w.key)):w.distr==4?k=>wu(k,w.asinh):w.distr==100?k=>w.fwd(k):k=>k;return k=>{let G=P(k),{_min:ee,_max:ue}=w,ge=ue-ee;return(G-ee)/ge}}function D(w){let P=b[w];if(P==null){let k=(i.scales||pa)[w]||pa;if(k.from!=null){D(k.from);let G=bn({},b[k.from],k,{key:w});G.valToPct=B(G),b[w]=G}else{P=b[w]=bn({},w==R?o_:aS,k),P.key=w;let G=P.time,ee=P.range,ue=$r(ee);if((w!=R||r==2&&!G)&&(ue&&(ee[0]==null||ee[1]==null)&&(ee={min:ee[0]==null?Hp:{mode:1,hard:ee[0],soft:ee[0]},max:ee[1]==null?Hp:{mode:1,hard:ee[1],soft:ee[1]}},ue=!1),!ue&&Cc(ee))){let ge=ee;ee=(be,Ae,Be)=>Ae==null?yo:uc(Ae,Be,ge)}P.range=vt(ee||(G?yS:w==R?P.distr==3?MS:P.distr==4?bS:g_:P.distr==3?__:P.distr==4?v_:SS)),P.auto=vt(ue?!1:P.auto),P.clamp=vt(P.clamp||oS),P._min=P._max=null,P.valToPct=B(P)}}}D("x"),D("y"),r==1&&M.forEach(w=>{D(w.scale)}),S.forEach(w=>{D(w.scale)});for(let w in i.scales)D(w);const O=b[R],W=O.distr;let j,F;O.ori==0?(vi(l,Ix),j=s,F=o):(vi(l,Nx),j=o,F=s);const Y={};for(let w in b){let P=b[w];(P.min!=null||P.max!=null)&&(Y[w]={min:P.min,max:P.max},P.min=P.max=null)}const ie=i.tzDate||(w=>new Date(An(w/_))),$=i.fmtDate||Xf,re=_==1?Iy(ie):Oy(ie),ne=jp(ie,Jp(_==1?Dy:Uy,$)),K=em(ie,Qp(ky,$)),se=[],de=n.legend=bn({},Hy,i.legend),he=n.cursor=bn({},qy,{drag:{y:r==2}},i.cursor),ae=de.show,_e=he.show,xe=de.markers;de.idxs=se,xe.width=vt(xe.width),xe.dash=vt(xe.dash),xe.stroke=vt(xe.stroke),xe.fill=vt(xe.fill);let me,Me,ze,tt=[],ke=[],rt,Ye=!1,Je={};if(de.live){const w=M[1]?M[1].values:null;Ye=w!=null,rt=Ye?w(n,1,0):{_:0};for(let P in rt)Je[P]=Bf}if(ae)if(me=Bi("table",Wx,l),ze=Bi("tbody",null,me),de.mount(n,me),Ye){Me=Bi("thead",null,me,ze);let w=Bi("tr",null,Me);Bi("th",null,w);for(var Tt in rt)Bi("th",Rp,w).textContent=Tt}else vi(me,Yx),de.live&&vi(me,Xx);const Rt={show:!0},It={show:!1};function bt(w,P){if(P==0&&(Ye||!de.live||r==2))return yo;let k=[],G=Bi("tr",qx,ze,ze.childNodes[P]);vi(G,w.class),w.show||vi(G,vs);let ee=Bi("th",null,G);if(xe.show){let be=wi($x,ee);if(P>0){let Ae=xe.width(n,P);Ae&&(be.style.border=Ae+"px "+xe.dash(n,P)+" "+xe.stroke(n,P)),be.style.background=xe.fill(n,P)}}let ue=wi(Rp,ee);w.label instanceof HTMLElement?ue.appendChild(w.label):ue.textContent=w.label,P>0&&(xe.show||(ue.style.color=w.width>0?xe.stroke(n,P):xe.fill(n,P)),ht("click",ee,be=>{if(he._lock)return;Fe(be);let Ae=M.indexOf(w);if((be.ctrlKey||be.metaKey)!=de.isolate){let Be=M.some((He,Ve)=>Ve>0&&Ve!=Ae&&He.show);M.forEach((He,Ve)=>{Ve>0&&$i(Ve,Be?Ve==Ae?Rt:It:Rt,!0,yn.setSeries)})}else $i(Ae,{show:!w.show},!0,yn.setSeries)},!1),nt&&ht(Dp,ee,be=>{he._lock||(Fe(be),$i(M.indexOf(w),Bs,!0,yn.setSeries))},!1));for(var ge in rt){let be=Bi("td",Zx,G);be.textContent="--",k.push(be)}return[G,k]}const an=new Map;function ht(w,P,k,G=!0){const ee=an.get(P)||{},ue=he.bind[w](n,P,k,G);ue&&(ys(w,P,ee[w]=ue),an.set(P,ee))}function Yt(w,P,k){const G=an.get(P)||{};for(let ee in G)(w==null||ee==w)&&(Lh(ee,P,G[ee]),delete G[ee]);w==null&&an.delete(P)}let Bt=0,qt=0,X=0,Te=0,Ke=0,je=0,we=Ke,Mt=je,Oe=X,$e=Te,u=0,y=0,x=0,N=0;n.bbox={};let U=!1,z=!1,Z=!1,V=!1,q=!1,oe=!1;function I(w,P,k){(k||w!=n.width||P!=n.height)&&Q(w,P),ct(!1),Z=!0,z=!0,Wn()}function Q(w,P){n.width=Bt=X=w,n.height=qt=Te=P,Ke=je=0,ve(),Ee();let k=n.bbox;u=k.left=ms(Ke*Pt,.5),y=k.top=ms(je*Pt,.5),x=k.width=ms(X*Pt,.5),N=k.height=ms(Te*Pt,.5)}const te=3;function ye(){let w=!1,P=0;for(;!w;){P++;let k=Is(P),G=qi(P);w=P==te||k&&G,w||(Q(n.width,n.height),z=!0)}}function pe({width:w,height:P}){I(w,P)}n.setSize=pe;function ve(){let w=!1,P=!1,k=!1,G=!1;S.forEach((ee,ue)=>{if(ee.show&&ee._show){let{side:ge,_size:be}=ee,Ae=ge%2,Be=ee.label!=null?ee.labelSize:0,He=be+Be;He>0&&(Ae?(X-=He,ge==3?(Ke+=He,G=!0):k=!0):(Te-=He,ge==0?(je+=He,w=!0):P=!0))}}),Xi[0]=w,Xi[1]=k,Xi[2]=P,Xi[3]=G,X-=Ii[1]+Ii[3],Ke+=Ii[3],Te-=Ii[2]+Ii[0],je+=Ii[0]}function Ee(){let w=Ke+X,P=je+Te,k=Ke,G=je;function ee(ue,ge){switch(ue){case 1:return w+=ge,w-ge;case 2:return P+=ge,P-ge;case 3:return k-=ge,k+ge;case 0:return G-=ge,G+ge}}S.forEach((ue,ge)=>{if(ue.show&&ue._show){let be=ue.side;ue._pos=ee(be,ue._size),ue.label!=null&&(ue._lpos=ee(be,ue.labelSize))}})}if(he.dataIdx==null){let w=he.hover,P=w.skip=new Set(w.skip??[]);P.add(void 0);let k=w.prox=vt(w.prox),G=w.bias??=0;he.dataIdx=(ee,ue,ge,be)=>{if(ue==0)return ge;let Ae=ge,Be=k(ee,ue,ge,be)??Ht,He=Be>=0&&Be<Ht,Ve=O.ori==0?X:Te,ot=he.left,Ct=e[0],Et=e[ue];if(P.has(Et[ge])){Ae=null;let mt=null,et=null,Ze;if(G==0||G==-1)for(Ze=ge;mt==null&&Ze-- >0;)P.has(Et[Ze])||(mt=Ze);if(G==0||G==1)for(Ze=ge;et==null&&Ze++<Et.length;)P.has(Et[Ze])||(et=Ze);if(mt!=null||et!=null)if(He){let Jt=mt==null?-1/0:j(Ct[mt],O,Ve,0),un=et==null?1/0:j(Ct[et],O,Ve,0),Nn=ot-Jt,kt=un-ot;Nn<=kt?Nn<=Be&&(Ae=mt):kt<=Be&&(Ae=et)}else Ae=et==null?mt:mt==null?et:ge-mt<=et-ge?mt:et}else He&&Tn(ot-j(Ct[ge],O,Ve,0))>Be&&(Ae=null);return Ae}}const Fe=w=>{he.event=w};he.idxs=se,he._lock=!1;let Se=he.points;Se.show=vt(Se.show),Se.size=vt(Se.size),Se.stroke=vt(Se.stroke),Se.width=vt(Se.width),Se.fill=vt(Se.fill);const We=n.focus=bn({},i.focus||{alpha:.3},he.focus),nt=We.prox>=0,Pe=nt&&Se.one;let lt=[],$t=[],Zn=[];function Do(w,P){let k=Se.show(n,P);if(k instanceof HTMLElement)return vi(k,Vx),vi(k,w.class),ji(k,-10,-10,X,Te),m.insertBefore(k,lt[P]),k}function Ps(w,P){if(r==1||P>0){let k=r==1&&b[w.scale].time,G=w.value;w.value=k?qp(G)?em(ie,Qp(G,$)):G||K:G||iS,w.label=w.label||(k?Zy:$y)}if(Pe||P>0){w.width=w.width==null?1:w.width,w.paths=w.paths||_S||ay,w.fillTo=vt(w.fillTo||lS),w.pxAlign=+At(w.pxAlign,E),w.pxRound=cm(w.pxAlign),w.stroke=vt(w.stroke||null),w.fill=vt(w.fill||null),w._stroke=w._fill=w._paths=w._focus=null;let k=rS(ni(1,w.width),1),G=w.points=bn({},{size:k,width:ni(1,k*.2),stroke:w.stroke,space:k*2,paths:vS,_stroke:null,_fill:null},w.points);G.show=vt(G.show),G.filter=vt(G.filter),G.fill=vt(G.fill),G.stroke=vt(G.stroke),G.paths=vt(G.paths),G.pxAlign=w.pxAlign}if(ae){let k=bt(w,P);tt.splice(P,0,k[0]),ke.splice(P,0,k[1]),de.values.push(null)}if(_e){se.splice(P,0,null);let k=null;Pe?P==0&&(k=Do(w,P)):P>0&&(k=Do(w,P)),lt.splice(P,0,k),$t.splice(P,0,0),Zn.splice(P,0,0)}In("addSeries",P)}function Fc(w,P){P=P??M.length,w=r==1?Fh(w,P,nm,am):Fh(w,P,{},om),M.splice(P,0,w),Ps(M[P],P)}n.addSeries=Fc;function Ba(w){if(M.splice(w,1),ae){de.values.splice(w,1),ke.splice(w,1);let P=tt.splice(w,1)[0];Yt(null,P.firstChild),P.remove()}_e&&(se.splice(w,1),lt.splice(w,1)[0].remove(),$t.splice(w,1),Zn.splice(w,1)),In("delSeries",w)}n.delSeries=Ba;const Xi=[!1,!1,!1,!1];function dr(w,P){if(w._show=w.show,w.show){let k=w.side%2,G=b[w.scale];G==null&&(w.scale=k?M[1].scale:R,G=b[w.scale]);let ee=G.time;w.size=vt(w.size),w.space=vt(w.space),w.rotate=vt(w.rotate),$r(w.incrs)&&w.incrs.forEach(ge=>{!ts.has(ge)&&ts.set(ge,H0(ge))}),w.incrs=vt(w.incrs||(G.distr==2?Cy:ee?_==1?Ly:Ny:gs)),w.splits=vt(w.splits||(ee&&G.distr==1?re:G.distr==3?Ih:G.distr==4?jy:Jy)),w.stroke=vt(w.stroke),w.grid.stroke=vt(w.grid.stroke),w.ticks.stroke=vt(w.ticks.stroke),w.border.stroke=vt(w.border.stroke);let ue=w.values;w.values=$r(ue)&&!$r(ue[0])?vt(ue):ee?$r(ue)?jp(ie,Jp(ue,$)):qp(ue)?Fy(ie,ue):ue||ne:ue||Ky,w.filter=vt(w.filter||(G.distr>=3&&G.log==10?tS:G.distr==3&&G.log==2?nS:B0)),w.font=dm(w.font),w.labelFont=dm(w.labelFont),w._size=w.size(n,null,P,0),w._space=w._rotate=w._incrs=w._found=w._splits=w._values=null,w._size>0&&(Xi[P]=!0,w._el=wi(Bx,f))}}function pr(w,P,k,G){let[ee,ue,ge,be]=k,Ae=P%2,Be=0;return Ae==0&&(be||ue)&&(Be=P==0&&!ee||P==2&&!ge?An(tm.size/3):0),Ae==1&&(ee||ge)&&(Be=P==1&&!ue||P==3&&!be?An(rm.size/2):0),Be}const Io=n.padding=(i.padding||[pr,pr,pr,pr]).map(w=>vt(At(w,pr))),Ii=n._padding=Io.map((w,P)=>w(n,P,Xi,0));let ln,dn=null,pn=null;const Yi=r==1?M[0].idxs:null;let hi=null,Ir=!1;function No(w,P){if(e=w??[],n.data=n._data=e,r==2){ln=0;for(let k=1;k<M.length;k++)ln+=e[k][0].length}else{e.length==0&&(n.data=n._data=e=[[]]),hi=e[0],ln=hi.length;let k=e;if(W==2){k=e.slice();let G=k[0]=Array(ln);for(let ee=0;ee<ln;ee++)G[ee]=ee}n._data=e=k}if(ct(!0),In("setData"),W==2&&(Z=!0),P!==!1){let k=O;k.auto(n,Ir)?Uo():Or(R,k.min,k.max),V=V||he.left>=0,oe=!0,Wn()}}n.setData=No;function Uo(){Ir=!0;let w,P;r==1&&(ln>0?(dn=Yi[0]=0,pn=Yi[1]=ln-1,w=e[0][dn],P=e[0][pn],W==2?(w=dn,P=pn):w==P&&(W==3?[w,P]=Tc(w,w,O.log,!1):W==4?[w,P]=Hf(w,w,O.log,!1):O.time?P=w+An(86400/_):[w,P]=uc(w,P,Gf,!0))):(dn=Yi[0]=w=null,pn=Yi[1]=P=null)),Or(R,w,P)}let Ls,Nr,Ds,L,J,fe,le,ce,Re,Le;function Ce(w,P,k,G,ee,ue){w??=Pp,k??=Wf,G??="butt",ee??=Pp,ue??="round",w!=Ls&&(d.strokeStyle=Ls=w),ee!=Nr&&(d.fillStyle=Nr=ee),P!=Ds&&(d.lineWidth=Ds=P),ue!=J&&(d.lineJoin=J=ue),G!=fe&&(d.lineCap=fe=G),k!=L&&d.setLineDash(L=k)}function Ie(w,P,k,G){P!=Nr&&(d.fillStyle=Nr=P),w!=le&&(d.font=le=w),k!=ce&&(d.textAlign=ce=k),G!=Re&&(d.textBaseline=Re=G)}function qe(w,P,k,G,ee=0){if(G.length>0&&w.auto(n,Ir)&&(P==null||P.min==null)){let ue=At(dn,0),ge=At(pn,G.length-1),be=k.min==null?ty(G,ue,ge,ee,w.distr==3):[k.min,k.max];w.min=Gi(w.min,k.min=be[0]),w.max=ni(w.max,k.max=be[1])}}const it={min:null,max:null};function dt(){for(let G in b){let ee=b[G];Y[G]==null&&(ee.min==null||Y[R]!=null&&ee.auto(n,Ir))&&(Y[G]=it)}for(let G in b){let ee=b[G];Y[G]==null&&ee.from!=null&&Y[ee.from]!=null&&(Y[G]=it)}Y[R]!=null&&ct(!0);let w={};for(let G in Y){let ee=Y[G];if(ee!=null){let ue=w[G]=So(b[G],uy);if(ee.min!=null)bn(ue,ee);else if(G!=R||r==2)if(ln==0&&ue.from==null){let ge=ue.range(n,null,null,G);ue.min=ge[0],ue.max=ge[1]}else ue.min=Ht,ue.max=-Ht}}if(ln>0){M.forEach((G,ee)=>{if(r==1){let ue=G.scale,ge=Y[ue];if(ge==null)return;let be=w[ue];if(ee==0){let Ae=be.range(n,be.min,be.max,ue);be.min=Ae[0],be.max=Ae[1],dn=zi(be.min,e[0]),pn=zi(be.max,e[0]),pn-dn>1&&(e[0][dn]<be.min&&dn++,e[0][pn]>be.max&&pn--),G.min=hi[dn],G.max=hi[pn]}else G.show&&G.auto&&qe(be,ge,G,e[ee],G.sorted);G.idxs[0]=dn,G.idxs[1]=pn}else if(ee>0&&G.show&&G.auto){let[ue,ge]=G.facets,be=ue.scale,Ae=ge.scale,[Be,He]=e[ee],Ve=w[be],ot=w[Ae];Ve!=null&&qe(Ve,Y[be],ue,Be,ue.sorted),ot!=null&&qe(ot,Y[Ae],ge,He,ge.sorted),G.min=ge.min,G.max=ge.max}});for(let G in w){let ee=w[G],ue=Y[G];if(ee.from==null&&(ue==null||ue.min==null)){let ge=ee.range(n,ee.min==Ht?null:ee.min,ee.max==-Ht?null:ee.max,G);ee.min=ge[0],ee.max=ge[1]}}}for(let G in w){let ee=w[G];if(ee.from!=null){let ue=w[ee.from];if(ue.min==null)ee.min=ee.max=null;else{let ge=ee.range(n,ue.min,ue.max,G);ee.min=ge[0],ee.max=ge[1]}}}let P={},k=!1;for(let G in w){let ee=w[G],ue=b[G];if(ue.min!=ee.min||ue.max!=ee.max){ue.min=ee.min,ue.max=ee.max;let ge=ue.distr;ue._min=ge==3?Ar(ue.min):ge==4?wu(ue.min,ue.asinh):ge==100?ue.fwd(ue.min):ue.min,ue._max=ge==3?Ar(ue.max):ge==4?wu(ue.max,ue.asinh):ge==100?ue.fwd(ue.max):ue.max,P[G]=k=!0}}if(k){M.forEach((G,ee)=>{r==2?ee>0&&P.y&&(G._paths=null):P[G.scale]&&(G._paths=null)});for(let G in P)Z=!0,In("setScale",G);_e&&he.left>=0&&(V=oe=!0)}for(let G in Y)Y[G]=null}function Xe(w){let P=Dh(dn-1,0,ln-1),k=Dh(pn+1,0,ln-1);for(;w[P]==null&&P>0;)P--;for(;w[k]==null&&k<ln-1;)k++;return[P,k]}function pt(){if(ln>0){let w=M.some(P=>P._focus)&&Le!=We.alpha;w&&(d.globalAlpha=Le=We.alpha),M.forEach((P,k)=>{if(k>0&&P.show&&(nn(k,!1),nn(k,!0),P._paths==null)){let G=Le;Le!=P.alpha&&(d.globalAlpha=Le=P.alpha);let ee=r==2?[0,e[k][0].length-1]:Xe(e[k]);P._paths=P.paths(n,k,ee[0],ee[1]),Le!=G&&(d.globalAlpha=Le=G)}}),M.forEach((P,k)=>{if(k>0&&P.show){let G=Le;Le!=P.alpha&&(d.globalAlpha=Le=P.alpha),P._paths!=null&&Nt(k,!1);{let ee=P._paths!=null?P._paths.gaps:null,ue=P.points.show(n,k,dn,pn,ee),ge=P.points.filter(n,k,ue,ee);(ue||ge)&&(P.points._paths=P.points.paths(n,k,dn,pn,ge),Nt(k,!0))}Le!=G&&(d.globalAlpha=Le=G),In("drawSeries",k)}}),w&&(d.globalAlpha=Le=1)}}function nn(w,P){let k=P?M[w].points:M[w];k._stroke=k.stroke(n,w),k._fill=k.fill(n,w)}function Nt(w,P){let k=P?M[w].points:M[w],{stroke:G,fill:ee,clip:ue,flags:ge,_stroke:be=k._stroke,_fill:Ae=k._fill,_width:Be=k.width}=k._paths;Be=Gt(Be*Pt,3);let He=null,Ve=Be%2/2;P&&Ae==null&&(Ae=Be>0?"#fff":be);let ot=k.pxAlign==1&&Ve>0;if(ot&&d.translate(Ve,Ve),!P){let Ct=u-Be/2,Et=y-Be/2,mt=x+Be,et=N+Be;He=new Path2D,He.rect(Ct,Et,mt,et)}P?Ge(be,Be,k.dash,k.cap,Ae,G,ee,ge,ue):Ut(w,be,Be,k.dash,k.cap,Ae,G,ee,ge,He,ue),ot&&d.translate(-Ve,-Ve)}function Ut(w,P,k,G,ee,ue,ge,be,Ae,Be,He){let Ve=!1;Ae!=0&&C.forEach((ot,Ct)=>{if(ot.series[0]==w){let Et=M[ot.series[1]],mt=e[ot.series[1]],et=(Et._paths||pa).band;$r(et)&&(et=ot.dir==1?et[0]:et[1]);let Ze,Jt=null;Et.show&&et&&iy(mt,dn,pn)?(Jt=ot.fill(n,Ct)||ue,Ze=Et._paths.clip):et=null,Ge(P,k,G,ee,Jt,ge,be,Ae,Be,He,Ze,et),Ve=!0}}),Ve||Ge(P,k,G,ee,ue,ge,be,Ae,Be,He)}const En=Mo|Uh;function Ge(w,P,k,G,ee,ue,ge,be,Ae,Be,He,Ve){Ce(w,P,k,G,ee),(Ae||Be||Ve)&&(d.save(),Ae&&d.clip(Ae),Be&&d.clip(Be)),Ve?(be&En)==En?(d.clip(Ve),He&&d.clip(He),_t(ee,ge),_n(w,ue,P)):be&Uh?(_t(ee,ge),d.clip(Ve),_n(w,ue,P)):be&Mo&&(d.save(),d.clip(Ve),He&&d.clip(He),_t(ee,ge),d.restore(),_n(w,ue,P)):(_t(ee,ge),_n(w,ue,P)),(Ae||Be||Ve)&&d.restore()}function _n(w,P,k){k>0&&(P instanceof Map?P.forEach((G,ee)=>{d.strokeStyle=Ls=ee,d.stroke(G)}):P!=null&&w&&d.stroke(P))}function _t(w,P){P instanceof Map?P.forEach((k,G)=>{d.fillStyle=Nr=G,d.fill(k)}):P!=null&&w&&d.fill(P)}function mr(w,P,k,G){let ee=S[w],ue;if(G<=0)ue=[0,0];else{let ge=ee._space=ee.space(n,w,P,k,G),be=ee._incrs=ee.incrs(n,w,P,k,G,ge);ue=ES(P,k,be,G,ge)}return ee._found=ue}function vn(w,P,k,G,ee,ue,ge,be,Ae,Be){let He=ge%2/2;E==1&&d.translate(He,He),Ce(be,ge,Ae,Be,be),d.beginPath();let Ve,ot,Ct,Et,mt=ee+(G==0||G==3?-ue:ue);k==0?(ot=ee,Et=mt):(Ve=ee,Ct=mt);for(let et=0;et<w.length;et++)P[et]!=null&&(k==0?Ve=Ct=w[et]:ot=Et=w[et],d.moveTo(Ve,ot),d.lineTo(Ct,Et));d.stroke(),E==1&&d.translate(-He,-He)}function Is(w){let P=!0;return S.forEach((k,G)=>{if(!k.show)return;let ee=b[k.scale];if(ee.min==null){k._show&&(P=!1,k._show=!1,ct(!1));return}else k._show||(P=!1,k._show=!0,ct(!1));let ue=k.side,ge=ue%2,{min:be,max:Ae}=ee,[Be,He]=mr(G,be,Ae,ge==0?X:Te);if(He==0)return;let Ve=ee.distr==2,ot=k._splits=k.splits(n,G,be,Ae,Be,He,Ve),Ct=ee.distr==2?ot.map(Ze=>hi[Ze]):ot,Et=ee.distr==2?hi[ot[1]]-hi[ot[0]]:Be,mt=k._values=k.values(n,k.filter(n,Ct,G,He,Et),G,He,Et);k._rotate=ue==2?k.rotate(n,mt,G,He):0;let et=k._size;k._size=Ti(k.size(n,mt,G,w)),et!=null&&k._size!=et&&(P=!1)}),P}function qi(w){let P=!0;return Io.forEach((k,G)=>{let ee=k(n,G,Xi,w);ee!=Ii[G]&&(P=!1),Ii[G]=ee}),P}function gr(){for(let w=0;w<S.length;w++){let P=S[w];if(!P.show||!P._show)continue;let k=P.side,G=k%2,ee,ue,ge=P.stroke(n,w),be=k==0||k==3?-1:1,[Ae,Be]=P._found;if(P.label!=null){let jn=P.labelGap*be,pi=An((P._lpos+jn)*Pt);Ie(P.labelFont[0],ge,"center",k==2?Go:Cp),d.save(),G==1?(ee=ue=0,d.translate(pi,An(y+N/2)),d.rotate((k==3?-Xl:Xl)/2)):(ee=An(u+x/2),ue=pi);let as=F0(P.label)?P.label(n,w,Ae,Be):P.label;d.fillText(as,ee,ue),d.restore()}if(Be==0)continue;let He=b[P.scale],Ve=G==0?x:N,ot=G==0?u:y,Ct=P._splits,Et=He.distr==2?Ct.map(jn=>hi[jn]):Ct,mt=He.distr==2?hi[Ct[1]]-hi[Ct[0]]:Ae,et=P.ticks,Ze=P.border,Jt=et.show?et.size:0,un=An(Jt*Pt),Nn=An((P.alignTo==2?P._size-Jt-P.gap:P.gap)*Pt),kt=P._rotate*-Xl/180,hn=g(P._pos*Pt),fi=(un+Nn)*be,Jn=hn+fi;ue=G==0?Jn:0,ee=G==1?Jn:0;let Mi=P.font[0],Ni=P.align==1?Gs:P.align==2?Mu:kt>0?Gs:kt<0?Mu:G==0?"center":k==3?Mu:Gs,Ki=kt||G==1?"middle":k==2?Go:Cp;Ie(Mi,ge,Ni,Ki);let di=P.font[1]*P.lineGap,bi=Ct.map(jn=>g(a(jn,He,Ve,ot))),Ui=P._values;for(let jn=0;jn<Ui.length;jn++){let pi=Ui[jn];if(pi!=null){G==0?ee=bi[jn]:ue=bi[jn],pi=""+pi;let as=pi.indexOf(`
`)==-1?[pi]:pi.split(/\n/gm);for(let Qn=0;Qn<as.length;Qn++){let Bd=as[Qn];kt?(d.save(),d.translate(ee,ue+Qn*di),d.rotate(kt),d.fillText(Bd,0,0),d.restore()):d.fillText(Bd,ee,ue+Qn*di)}}}et.show&&vn(bi,et.filter(n,Et,w,Be,mt),G,k,hn,un,Gt(et.width*Pt,3),et.stroke(n,w),et.dash,et.cap);let Ji=P.grid;Ji.show&&vn(bi,Ji.filter(n,Et,w,Be,mt),G,G==0?2:1,G==0?y:u,G==0?N:x,Gt(Ji.width*Pt,3),Ji.stroke(n,w),Ji.dash,Ji.cap),Ze.show&&vn([hn],[1],G==0?1:0,G==0?1:2,G==1?y:u,G==1?N:x,Gt(Ze.width*Pt,3),Ze.stroke(n,w),Ze.dash,Ze.cap)}In("drawAxes")}function ct(w){M.forEach((P,k)=>{k>0&&(P._paths=null,w&&(r==1?(P.min=null,P.max=null):P.facets.forEach(G=>{G.min=null,G.max=null})))})}let cn=!1,Kn=!1,Ot=[];function xn(){Kn=!1;for(let w=0;w<Ot.length;w++)In(...Ot[w]);Ot.length=0}function Wn(){cn||(_y(Sd),cn=!0)}function za(w,P=!1){cn=!0,Kn=P,w(n),Sd(),P&&Ot.length>0&&queueMicrotask(xn)}n.batch=za;function Sd(){if(U&&(dt(),U=!1),Z&&(ye(),Z=!1),z){if(jt(p,Gs,Ke),jt(p,Go,je),jt(p,ia,X),jt(p,ra,Te),jt(m,Gs,Ke),jt(m,Go,je),jt(m,ia,X),jt(m,ra,Te),jt(f,ia,Bt),jt(f,ra,qt),h.width=An(Bt*Pt),h.height=An(qt*Pt),S.forEach(({_el:w,_show:P,_size:k,_pos:G,side:ee})=>{if(w!=null)if(P){let ue=ee===3||ee===0?k:0,ge=ee%2==1;jt(w,ge?"left":"top",G-ue),jt(w,ge?"width":"height",k),jt(w,ge?"top":"left",ge?je:Ke),jt(w,ge?"height":"width",ge?Te:X),Ph(w,vs)}else vi(w,vs)}),Ls=Nr=Ds=J=fe=le=ce=Re=L=null,Le=1,ko(!0),Ke!=we||je!=Mt||X!=Oe||Te!=$e){ct(!1);let w=X/Oe,P=Te/$e;if(_e&&!V&&he.left>=0){he.left*=w,he.top*=P,Ns&&ji(Ns,An(he.left),0,X,Te),Us&&ji(Us,0,An(he.top),X,Te);for(let k=0;k<lt.length;k++){let G=lt[k];G!=null&&($t[k]*=w,Zn[k]*=P,ji(G,Ti($t[k]),Ti(Zn[k]),X,Te))}}if(Kt.show&&!q&&Kt.left>=0&&Kt.width>0){Kt.left*=w,Kt.width*=w,Kt.top*=P,Kt.height*=P;for(let k in Vc)jt(ks,k,Kt[k])}we=Ke,Mt=je,Oe=X,$e=Te}In("setSize"),z=!1}Bt>0&&qt>0&&(d.clearRect(0,0,h.width,h.height),In("drawClear"),A.forEach(w=>w()),In("draw")),Kt.show&&q&&(Ha(Kt),q=!1),_e&&V&&(os(null,!0,!1),V=!1),de.show&&de.live&&oe&&(Hc(),oe=!1),c||(c=!0,n.status=1,In("ready")),Ir=!1,cn=!1}n.redraw=(w,P)=>{Z=P||!1,w!==!1?Or(R,O.min,O.max):Wn()};function kc(w,P){let k=b[w];if(k.from==null){if(ln==0){let G=k.range(n,P.min,P.max,w);P.min=G[0],P.max=G[1]}if(P.min>P.max){let G=P.min;P.min=P.max,P.max=G}if(ln>1&&P.min!=null&&P.max!=null&&P.max-P.min<1e-16)return;w==R&&k.distr==2&&ln>0&&(P.min=zi(P.min,e[0]),P.max=zi(P.max,e[0]),P.min==P.max&&P.max++),Y[w]=P,U=!0,Wn()}}n.setScale=kc;let Bc,zc,Ns,Us,Md,bd,Os,Fs,Ed,wd,Zt,Qt,Ur=!1;const kn=he.drag;let Ln=kn.x,Dn=kn.y;_e&&(he.x&&(Bc=wi(Hx,m)),he.y&&(zc=wi(Gx,m)),O.ori==0?(Ns=Bc,Us=zc):(Ns=zc,Us=Bc),Zt=he.left,Qt=he.top);const Kt=n.select=bn({show:!0,over:!0,left:0,width:0,top:0,height:0},i.select),ks=Kt.show?wi(zx,Kt.over?m:p):null;function Ha(w,P){if(Kt.show){for(let k in w)Kt[k]=w[k],k in Vc&&jt(ks,k,w[k]);P!==!1&&In("setSelect")}}n.setSelect=Ha;function Av(w){if(M[w].show)ae&&Ph(tt[w],vs);else if(ae&&vi(tt[w],vs),_e){let k=Pe?lt[0]:lt[w];k!=null&&ji(k,-10,-10,X,Te)}}function Or(w,P,k){kc(w,{min:P,max:k})}function $i(w,P,k,G){P.focus!=null&&Lv(w),P.show!=null&&M.forEach((ee,ue)=>{ue>0&&(w==ue||w==null)&&(ee.show=P.show,Av(ue),r==2?(Or(ee.facets[0].scale,null,null),Or(ee.facets[1].scale,null,null)):Or(ee.scale,null,null),Wn())}),k!==!1&&In("setSeries",w,P),G&&Bo("setSeries",n,w,P)}n.setSeries=$i;function Tv(w,P){bn(C[w],P)}function Rv(w,P){w.fill=vt(w.fill||null),w.dir=At(w.dir,-1),P=P??C.length,C.splice(P,0,w)}function Cv(w){w==null?C.length=0:C.splice(w,1)}n.addBand=Rv,n.setBand=Tv,n.delBand=Cv;function Pv(w,P){M[w].alpha=P,_e&&lt[w]!=null&&(lt[w].style.opacity=P),ae&&tt[w]&&(tt[w].style.opacity=P)}let _r,Fr,ss;const Bs={focus:!0};function Lv(w){if(w!=ss){let P=w==null,k=We.alpha!=1;M.forEach((G,ee)=>{if(r==1||ee>0){let ue=P||ee==0||ee==w;G._focus=P?null:ue,k&&Pv(ee,ue?1:We.alpha)}}),ss=w,k&&Wn()}}ae&&nt&&ht(Ip,me,w=>{he._lock||(Fe(w),ss!=null&&$i(null,Bs,!0,yn.setSeries))});function Zi(w,P,k){let G=b[P];k&&(w=w/Pt-(G.ori==1?je:Ke));let ee=X;G.ori==1&&(ee=Te,w=ee-w),G.dir==-1&&(w=ee-w);let ue=G._min,ge=G._max,be=w/ee,Ae=ue+(ge-ue)*be,Be=G.distr;return Be==3?xo(10,Ae):Be==4?sy(Ae,G.asinh):Be==100?G.bwd(Ae):Ae}function Dv(w,P){let k=Zi(w,R,P);return zi(k,e[0],dn,pn)}n.valToIdx=w=>zi(w,e[0]),n.posToIdx=Dv,n.posToVal=Zi,n.valToPos=(w,P,k)=>b[P].ori==0?s(w,b[P],k?x:X,k?u:0):o(w,b[P],k?N:Te,k?y:0),n.setCursor=(w,P,k)=>{Zt=w.left,Qt=w.top,os(null,P,k)};function Ad(w,P){jt(ks,Gs,Kt.left=w),jt(ks,ia,Kt.width=P)}function Td(w,P){jt(ks,Go,Kt.top=w),jt(ks,ra,Kt.height=P)}let Oo=O.ori==0?Ad:Td,Fo=O.ori==1?Ad:Td;function Iv(){if(ae&&de.live)for(let w=r==2?1:0;w<M.length;w++){if(w==0&&Ye)continue;let P=de.values[w],k=0;for(let G in P)ke[w][k++].firstChild.nodeValue=P[G]}}function Hc(w,P){if(w!=null&&(w.idxs?w.idxs.forEach((k,G)=>{se[G]=k}):cy(w.idx)||se.fill(w.idx),de.idx=se[0]),ae&&de.live){for(let k=0;k<M.length;k++)(k>0||r==1&&!Ye)&&Nv(k,se[k]);Iv()}oe=!1,P!==!1&&In("setLegend")}n.setLegend=Hc;function Nv(w,P){let k=M[w],G=w==0&&W==2?hi:e[w],ee;Ye?ee=k.values(n,w,P)??Je:(ee=k.value(n,P==null?null:G[P],w,P),ee=ee==null?Je:{_:ee}),de.values[w]=ee}function os(w,P,k){Ed=Zt,wd=Qt,[Zt,Qt]=he.move(n,Zt,Qt),he.left=Zt,he.top=Qt,_e&&(Ns&&ji(Ns,An(Zt),0,X,Te),Us&&ji(Us,0,An(Qt),X,Te));let G,ee=dn>pn;_r=Ht,Fr=null;let ue=O.ori==0?X:Te,ge=O.ori==1?X:Te;if(Zt<0||ln==0||ee){G=he.idx=null;for(let be=0;be<M.length;be++){let Ae=lt[be];Ae!=null&&ji(Ae,-10,-10,X,Te)}nt&&$i(null,Bs,!0,w==null&&yn.setSeries),de.live&&(se.fill(G),oe=!0)}else{let be,Ae,Be;r==1&&(be=O.ori==0?Zt:Qt,Ae=Zi(be,R),G=he.idx=zi(Ae,e[0],dn,pn),Be=j(e[0][G],O,ue,0));let He=-10,Ve=-10,ot=0,Ct=0,Et=!0,mt="",et="";for(let Ze=r==2?1:0;Ze<M.length;Ze++){let Jt=M[Ze],un=se[Ze],Nn=un==null?null:r==1?e[Ze][un]:e[Ze][1][un],kt=he.dataIdx(n,Ze,G,Ae),hn=kt==null?null:r==1?e[Ze][kt]:e[Ze][1][kt];if(oe=oe||hn!=Nn||kt!=un,se[Ze]=kt,Ze>0&&Jt.show){let fi=kt==null?-10:kt==G?Be:j(r==1?e[0][kt]:e[Ze][0][kt],O,ue,0),Jn=hn==null?-10:F(hn,r==1?b[Jt.scale]:b[Jt.facets[1].scale],ge,0);if(nt&&hn!=null){let Mi=O.ori==1?Zt:Qt,Ni=Tn(We.dist(n,Ze,kt,Jn,Mi));if(Ni<_r){let Ki=We.bias;if(Ki!=0){let di=Zi(Mi,Jt.scale),bi=hn>=0?1:-1,Ui=di>=0?1:-1;Ui==bi&&(Ui==1?Ki==1?hn>=di:hn<=di:Ki==1?hn<=di:hn>=di)&&(_r=Ni,Fr=Ze)}else _r=Ni,Fr=Ze}}if(oe||Pe){let Mi,Ni;O.ori==0?(Mi=fi,Ni=Jn):(Mi=Jn,Ni=fi);let Ki,di,bi,Ui,Ji,jn,pi=!0,as=Se.bbox;if(as!=null){pi=!1;let Qn=as(n,Ze);bi=Qn.left,Ui=Qn.top,Ki=Qn.width,di=Qn.height}else bi=Mi,Ui=Ni,Ki=di=Se.size(n,Ze);if(jn=Se.fill(n,Ze),Ji=Se.stroke(n,Ze),Pe)Ze==Fr&&_r<=We.prox&&(He=bi,Ve=Ui,ot=Ki,Ct=di,Et=pi,mt=jn,et=Ji);else{let Qn=lt[Ze];Qn!=null&&($t[Ze]=bi,Zn[Ze]=Ui,zp(Qn,Ki,di,pi),kp(Qn,jn,Ji),ji(Qn,Ti(bi),Ti(Ui),X,Te))}}}}if(Pe){let Ze=We.prox,Jt=ss==null?_r<=Ze:_r>Ze||Fr!=ss;if(oe||Jt){let un=lt[0];un!=null&&($t[0]=He,Zn[0]=Ve,zp(un,ot,Ct,Et),kp(un,mt,et),ji(un,Ti(He),Ti(Ve),X,Te))}}}if(Kt.show&&Ur)if(w!=null){let[be,Ae]=yn.scales,[Be,He]=yn.match,[Ve,ot]=w.cursor.sync.scales,Ct=w.cursor.drag;if(Ln=Ct._x,Dn=Ct._y,Ln||Dn){let{left:Et,top:mt,width:et,height:Ze}=w.select,Jt=w.scales[Ve].ori,un=w.posToVal,Nn,kt,hn,fi,Jn,Mi=be!=null&&Be(be,Ve),Ni=Ae!=null&&He(Ae,ot);Mi&&Ln?(Jt==0?(Nn=Et,kt=et):(Nn=mt,kt=Ze),hn=b[be],fi=j(un(Nn,Ve),hn,ue,0),Jn=j(un(Nn+kt,Ve),hn,ue,0),Oo(Gi(fi,Jn),Tn(Jn-fi))):Oo(0,ue),Ni&&Dn?(Jt==1?(Nn=Et,kt=et):(Nn=mt,kt=Ze),hn=b[Ae],fi=F(un(Nn,ot),hn,ge,0),Jn=F(un(Nn+kt,ot),hn,ge,0),Fo(Gi(fi,Jn),Tn(Jn-fi))):Fo(0,ge)}else Wc()}else{let be=Tn(Ed-Md),Ae=Tn(wd-bd);if(O.ori==1){let ot=be;be=Ae,Ae=ot}Ln=kn.x&&be>=kn.dist,Dn=kn.y&&Ae>=kn.dist;let Be=kn.uni;Be!=null?Ln&&Dn&&(Ln=be>=Be,Dn=Ae>=Be,!Ln&&!Dn&&(Ae>be?Dn=!0:Ln=!0)):kn.x&&kn.y&&(Ln||Dn)&&(Ln=Dn=!0);let He,Ve;Ln&&(O.ori==0?(He=Os,Ve=Zt):(He=Fs,Ve=Qt),Oo(Gi(He,Ve),Tn(Ve-He)),Dn||Fo(0,ge)),Dn&&(O.ori==1?(He=Os,Ve=Zt):(He=Fs,Ve=Qt),Fo(Gi(He,Ve),Tn(Ve-He)),Ln||Oo(0,ue)),!Ln&&!Dn&&(Oo(0,0),Fo(0,0))}if(kn._x=Ln,kn._y=Dn,w==null){if(k){if(kd!=null){let[be,Ae]=yn.scales;yn.values[0]=be!=null?Zi(O.ori==0?Zt:Qt,be):null,yn.values[1]=Ae!=null?Zi(O.ori==1?Zt:Qt,Ae):null}Bo(bu,n,Zt,Qt,X,Te,G)}if(nt){let be=k&&yn.setSeries,Ae=We.prox;ss==null?_r<=Ae&&$i(Fr,Bs,!0,be):_r>Ae?$i(null,Bs,!0,be):Fr!=ss&&$i(Fr,Bs,!0,be)}}oe&&(de.idx=G,Hc()),P!==!1&&In("setCursor")}let kr=null;Object.defineProperty(n,"rect",{get(){return kr==null&&ko(!1),kr}});function ko(w=!1){w?kr=null:(kr=m.getBoundingClientRect(),In("syncRect",kr))}function Rd(w,P,k,G,ee,ue,ge){he._lock||Ur&&w!=null&&w.movementX==0&&w.movementY==0||(Gc(w,P,k,G,ee,ue,ge,!1,w!=null),w!=null?os(null,!0,!0):os(P,!0,!1))}function Gc(w,P,k,G,ee,ue,ge,be,Ae){if(kr==null&&ko(!1),Fe(w),w!=null)k=w.clientX-kr.left,G=w.clientY-kr.top;else{if(k<0||G<0){Zt=-10,Qt=-10;return}let[Be,He]=yn.scales,Ve=P.cursor.sync,[ot,Ct]=Ve.values,[Et,mt]=Ve.scales,[et,Ze]=yn.match,Jt=P.axes[0].side%2==1,un=O.ori==0?X:Te,Nn=O.ori==1?X:Te,kt=Jt?ue:ee,hn=Jt?ee:ue,fi=Jt?G:k,Jn=Jt?k:G;if(Et!=null?k=et(Be,Et)?a(ot,b[Be],un,0):-10:k=un*(fi/kt),mt!=null?G=Ze(He,mt)?a(Ct,b[He],Nn,0):-10:G=Nn*(Jn/hn),O.ori==1){let Mi=k;k=G,G=Mi}}Ae&&(P==null||P.cursor.event.type==bu)&&((k<=1||k>=X-1)&&(k=ms(k,X)),(G<=1||G>=Te-1)&&(G=ms(G,Te))),be?(Md=k,bd=G,[Os,Fs]=he.move(n,k,G)):(Zt=k,Qt=G)}const Vc={width:0,height:0,left:0,top:0};function Wc(){Ha(Vc,!1)}let Cd,Pd,Ld,Dd;function Id(w,P,k,G,ee,ue,ge){Ur=!0,Ln=Dn=kn._x=kn._y=!1,Gc(w,P,k,G,ee,ue,ge,!0,!1),w!=null&&(ht(Eu,Rh,Nd,!1),Bo(Lp,n,Os,Fs,X,Te,null));let{left:be,top:Ae,width:Be,height:He}=Kt;Cd=be,Pd=Ae,Ld=Be,Dd=He}function Nd(w,P,k,G,ee,ue,ge){Ur=kn._x=kn._y=!1,Gc(w,P,k,G,ee,ue,ge,!1,!0);let{left:be,top:Ae,width:Be,height:He}=Kt,Ve=Be>0||He>0,ot=Cd!=be||Pd!=Ae||Ld!=Be||Dd!=He;if(Ve&&ot&&Ha(Kt),kn.setScale&&Ve&&ot){let Ct=be,Et=Be,mt=Ae,et=He;if(O.ori==1&&(Ct=Ae,Et=He,mt=be,et=Be),Ln&&Or(R,Zi(Ct,R),Zi(Ct+Et,R)),Dn)for(let Ze in b){let Jt=b[Ze];Ze!=R&&Jt.from==null&&Jt.min!=Ht&&Or(Ze,Zi(mt+et,Ze),Zi(mt,Ze))}Wc()}else he.lock&&(he._lock=!he._lock,os(P,!0,w!=null));w!=null&&(Yt(Eu,Rh),Bo(Eu,n,Zt,Qt,X,Te,null))}function Uv(w,P,k,G,ee,ue,ge){if(he._lock)return;Fe(w);let be=Ur;if(Ur){let Ae=!0,Be=!0,He=10,Ve,ot;O.ori==0?(Ve=Ln,ot=Dn):(Ve=Dn,ot=Ln),Ve&&ot&&(Ae=Zt<=He||Zt>=X-He,Be=Qt<=He||Qt>=Te-He),Ve&&Ae&&(Zt=Zt<Os?0:X),ot&&Be&&(Qt=Qt<Fs?0:Te),os(null,!0,!0),Ur=!1}Zt=-10,Qt=-10,se.fill(null),os(null,!0,!0),be&&(Ur=be)}function Ud(w,P,k,G,ee,ue,ge){he._lock||(Fe(w),Uo(),Wc(),w!=null&&Bo(Np,n,Zt,Qt,X,Te,null))}function Od(){S.forEach(wS),I(n.width,n.height,!0)}ys(cc,po,Od);const zs={};zs.mousedown=Id,zs.mousemove=Rd,zs.mouseup=Nd,zs.dblclick=Ud,zs.setSeries=(w,P,k,G)=>{let ee=yn.match[2];k=ee(n,P,k),k!=-1&&$i(k,G,!0,!1)},_e&&(ht(Lp,m,Id),ht(bu,m,Rd),ht(Dp,m,w=>{Fe(w),ko(!1)}),ht(Ip,m,Uv),ht(Np,m,Ud),Oh.add(n),n.syncRect=ko);const Ga=n.hooks=i.hooks||{};function In(w,P,k){Kn?Ot.push([w,P,k]):w in Ga&&Ga[w].forEach(G=>{G.call(null,n,P,k)})}(i.plugins||[]).forEach(w=>{for(let P in w.hooks)Ga[P]=(Ga[P]||[]).concat(w.hooks[P])});const Fd=(w,P,k)=>k,yn=bn({key:null,setSeries:!1,filters:{pub:Xp,sub:Xp},scales:[R,M[1]?M[1].scale:null],match:[Yp,Yp,Fd],values:[null,null]},he.sync);yn.match.length==2&&yn.match.push(Fd),he.sync=yn;const kd=yn.key,Xc=a_(kd);function Bo(w,P,k,G,ee,ue,ge){yn.filters.pub(w,P,k,G,ee,ue,ge)&&Xc.pub(w,P,k,G,ee,ue,ge)}Xc.sub(n);function Ov(w,P,k,G,ee,ue,ge){yn.filters.sub(w,P,k,G,ee,ue,ge)&&zs[w](null,P,k,G,ee,ue,ge)}n.pub=Ov;function Fv(){Xc.unsub(n),Oh.delete(n),an.clear(),Lh(cc,po,Od),l.remove(),me?.remove(),In("destroy")}n.destroy=Fv;function Yc(){In("init",i,e),No(e||i.data,!1),Y[R]?kc(R,Y[R]):Uo(),q=Kt.show&&(Kt.width>0||Kt.height>0),V=oe=!0,I(i.width,i.height)}return M.forEach(Ps),S.forEach(dr),t?t instanceof HTMLElement?(t.appendChild(l),Yc()):t(n,Yc):Yc(),n}$n.assign=bn;$n.fmtNum=Vf;$n.rangeNum=uc;$n.rangeLog=Tc;$n.rangeAsinh=Hf;$n.orient=Rs;$n.pxRatio=Pt;$n.join=gy;$n.fmtDate=Xf,$n.tzDate=Ty;$n.sync=a_;{$n.addGap=cS,$n.clipGaps=Pc;let i=$n.paths={points:d_};i.linear=m_,i.stepped=fS,i.bars=dS,i.spline=mS}function AS(i,e,t){const n=r=>{let s=0,o=i.length;for(;s<o;){const a=s+o>>1;i[a]<r?s=a+1:o=a}return s};return[Math.max(0,n(e)-1),Math.min(i.length,n(t)+1)]}function TS(i,e,t,n=0,r=i.length){n=Math.max(0,n),r=Math.min(i.length,r);const s=Math.max(0,r-n);if(t=Math.max(1,Math.floor(t)),s<=2*t){const l=new Float64Array(s);for(let h=0;h<s;h++)l[h]=i[n+h];return{x:l,ys:e.map(h=>{const d=new Float64Array(s);for(let f=0;f<s;f++)d[f]=h[n+f];return d})}}const o=2*t,a=new Float64Array(o),c=e.map(()=>new Float64Array(o));for(let l=0;l<t;l++){const h=n+Math.floor(l*s/t),d=n+Math.floor((l+1)*s/t);a[2*l]=i[h],a[2*l+1]=i[d-1];for(let f=0;f<e.length;f++){const p=e[f];let m=1/0,E=-1/0,g=h,_=h;for(let S=h;S<d;S++){const b=p[S];b<m&&(m=b,g=S),b>E&&(E=b,_=S)}m===1/0&&(m=NaN,E=NaN);const M=c[f];g<=_?(M[2*l]=m,M[2*l+1]=E):(M[2*l]=E,M[2*l+1]=m)}}return{x:a,ys:c}}const Cu=["#1f77b4","#ff7f0e","#2ca02c","#d62728","#9467bd","#8c564b","#e377c2","#7f7f7f","#17becf","#bcbd22","#393b79","#637939"],Pu=["#d62728","#2ca02c","#1f77b4"];class RS{constructor(e){this.root=e}root;panels=[];syncing=!1;lastCursor=0;duration=1;onSeek=null;onHover=null;draws=0;destroy(){for(const e of this.panels)e.u.destroy();this.panels=[],this.root.replaceChildren()}set(e,t){this.destroy(),this.duration=t;const n=Math.max(300,Math.floor((this.root.clientWidth-10)/2));for(const r of e){const s=document.createElement("div");s.className="plot",s.dataset.plot=r.id;const o=document.createElement("h4");if(o.textContent=`${r.title} [${r.unit}]`,r.note){const d=document.createElement("span");d.className="muted",d.style.fontWeight="400",d.textContent=` · ${r.note}`,o.appendChild(d)}s.appendChild(o),this.root.appendChild(s);const a={spec:r,head:document.createElement("div"),hovering:!1},c={width:n,height:170,cursor:{sync:{key:"vss",setSeries:!1},drag:{x:!0,y:!1,setScale:!0},bind:{dblclick:()=>()=>null},points:{size:5},y:!1},scales:{x:{time:!1,auto:!1,range:(d,f,p)=>[f,p]},y:{auto:!0,range:(d,f,p)=>this.yRange(r,f,p)}},axes:[{size:30,values:(d,f)=>f.map(p=>`${+p.toFixed(2)}s`)},{size:52}],legend:{live:!0},series:[{label:"t [s]",value:(d,f)=>f==null?"—":f.toFixed(3)},...r.names.map((d,f)=>({label:d,stroke:r.colors[f%r.colors.length],width:1,points:{show:!1},value:(p,m)=>m==null?"—":CS(m)}))],hooks:{setScale:[(d,f)=>{f==="x"&&this.onScale(a,d)}],draw:[d=>this.drawLimits(d,r)],setCursor:[d=>{a.hovering&&d.cursor.left!==void 0&&d.cursor.left>=0&&this.onHover?.(d.posToVal(d.cursor.left,"x"))}]}},l=this.decimated(r,0,t,n);a.u=new $n(c,l,s),a.head.className="playhead",a.u.over.appendChild(a.head);let h=0;a.u.over.addEventListener("mousedown",d=>{h=d.clientX}),a.u.over.addEventListener("mouseup",d=>{if(Math.abs(d.clientX-h)<4){const f=a.u.over.getBoundingClientRect();this.onSeek?.(a.u.posToVal(d.clientX-f.left,"x"))}}),a.u.over.addEventListener("dblclick",()=>this.setRange(0,this.duration)),a.u.over.addEventListener("mouseenter",()=>{a.hovering=!0}),a.u.over.addEventListener("mouseleave",()=>{a.hovering=!1,this.onHover?.(null)}),this.panels.push(a),a.u.setScale("x",{min:0,max:t})}}resize(){const e=Math.max(300,Math.floor((this.root.clientWidth-10)/2));for(const t of this.panels)Math.abs(t.u.width-e)>2&&t.u.setSize({width:e,height:170})}yRange(e,t,n){if(e.includeLimits)for(const s of e.limits)t=Math.min(t,s.value),n=Math.max(n,s.value);if(!Number.isFinite(t)||!Number.isFinite(n))return[0,1];const r=(n-t)*.06||Math.abs(n)*.1||1;return[t-r,n+r]}decimated(e,t,n,r){const[s,o]=AS(e.x,t,n),a=TS(e.x,e.ys,Math.max(50,r-60),s,o);return[a.x,...a.ys]}onScale(e,t){if(this.syncing)return;const{min:n,max:r}=t.scales.x;if(!(n===void 0||r===void 0||n===null||r===null)){this.syncing=!0;try{for(const s of this.panels)s!==e&&(s.u.scales.x.min!==n||s.u.scales.x.max!==r)&&s.u.setScale("x",{min:n,max:r}),s.u.setData(this.decimated(s.spec,n,r,s.u.width),!1),this.draws++}finally{this.syncing=!1}}}setRange(e,t){const n=this.panels[0];n&&n.u.setScale("x",{min:e,max:t})}drawLimits(e,t){const n=e.ctx,{min:r,max:s}=e.scales.y;if(!(r===void 0||s===void 0)){n.save(),n.lineWidth=1*devicePixelRatio,n.font=`${10*devicePixelRatio}px system-ui, sans-serif`;for(const o of t.limits){if(o.value<r||o.value>s)continue;const a=e.valToPos(o.value,"y",!0);n.strokeStyle=o.color,n.setLineDash((o.dash??[6,4]).map(c=>c*devicePixelRatio)),n.beginPath(),n.moveTo(e.bbox.left,a),n.lineTo(e.bbox.left+e.bbox.width,a),n.stroke(),n.fillStyle=o.color,n.textAlign="right",n.fillText(o.label,e.bbox.left+e.bbox.width-4*devicePixelRatio,a-3*devicePixelRatio)}n.restore()}}setTime(e,t=!1){const n=performance.now(),r=t||n-this.lastCursor>80;r&&(this.lastCursor=n);for(const s of this.panels){const o=s.u.valToPos(e,"x");s.head.style.transform=`translateX(${o}px)`,s.head.style.display=o<0||o>s.u.over.clientWidth?"none":"",r&&!this.panels.some(a=>a.hovering)&&s.u.setCursor({left:o,top:10},!1)}}get count(){return this.panels.length}seriesCounts(){return Object.fromEntries(this.panels.map(e=>[e.spec.id,e.u.series.length-1]))}}function CS(i){const e=Math.abs(i);return e>=100?i.toFixed(1):e>=1?i.toFixed(3):i.toFixed(4)}const jf="187",mo={ROTATE:0,DOLLY:1,PAN:2},co={ROTATE:0,PAN:1,DOLLY_PAN:2,DOLLY_ROTATE:3},PS=0,pm=1,LS=2,Yl=1,DS=2,oa=3,Es=0,ui=1,Ci=2,go=0,ma=1,mm=2,gm=3,_m=4,IS=5,lo=100,NS=101,US=102,OS=103,FS=104,kS=200,BS=201,zS=202,HS=203,x_=204,y_=205,GS=206,VS=207,WS=208,XS=209,YS=210,qS=211,$S=212,ZS=213,KS=214,kh=0,Bh=1,zh=2,Ea=3,Hh=4,Gh=5,Vh=6,Wh=7,Qf=0,JS=1,jS=2,Rr=0,S_=1,M_=2,b_=3,E_=4,w_=5,A_=6,T_=7,R_=300,bo=301,wa=302,Lu=303,Du=304,Xh=1e3,wr=1001,Yh=1002,Vn=1003,QS=1004,Qa=1005,ci=1006,Iu=1007,Jr=1008,xi=1009,C_=1010,P_=1011,Aa=1012,ed=1013,cr=1014,Vi=1015,ur=1016,td=1017,nd=1018,Eo=1020,L_=35902,D_=35899,I_=1021,N_=1022,or=1023,ns=1026,jr=1027,id=1028,rd=1029,ws=1030,sd=1031,od=1033,ql=33776,$l=33777,Zl=33778,Kl=33779,qh=35840,$h=35841,Zh=35842,Kh=35843,Jh=36196,jh=37492,Qh=37496,ef=37488,tf=37489,fc=37490,nf=37491,rf=37808,sf=37809,of=37810,af=37811,lf=37812,cf=37813,uf=37814,hf=37815,ff=37816,df=37817,pf=37818,mf=37819,gf=37820,_f=37821,vf=36492,xf=36494,yf=36495,Sf=36283,Mf=36284,dc=36285,bf=36286,eM=3200,Ef=0,tM=1,Kr="",Ri="srgb",pc="srgb-linear",mc="linear",Ft="srgb",Nu=7680,nM=519,iM=512,rM=513,sM=514,U_=515,oM=516,aM=517,O_=518,F_=519,k_=35044,vm="300 es",Wi=2e3,Ta=2001;function lM(i){for(let e=i.length-1;e>=0;--e)if(i[e]>=65535)return!0;return!1}function gc(i){return document.createElementNS("http://www.w3.org/1999/xhtml",i)}function cM(){const i=gc("canvas");return i.style.display="block",i}const xm={};function _c(...i){const e="THREE."+i.shift();console.log(e,...i)}function B_(i){const e=i[0];if(typeof e=="string"&&e.startsWith("TSL:")){const t=i[1];t&&t.isStackTrace?i[0]+=" "+t.getLocation():i[1]='Stack trace not available. Enable "THREE.Node.captureStackTrace" to capture stack traces.'}return i}function Qe(...i){i=B_(i);const e="THREE."+i.shift();{const t=i[0];t&&t.isStackTrace?console.warn(t.getError(e)):console.warn(e,...i)}}function wt(...i){i=B_(i);const e="THREE."+i.shift();{const t=i[0];t&&t.isStackTrace?console.error(t.getError(e)):console.error(e,...i)}}function Jl(...i){const e=i.join(" ");e in xm||(xm[e]=!0,Qe(...i))}function uM(i,e,t){return new Promise(function(n,r){function s(){switch(i.clientWaitSync(e,i.SYNC_FLUSH_COMMANDS_BIT,0)){case i.WAIT_FAILED:r();break;case i.TIMEOUT_EXPIRED:setTimeout(s,t);break;default:n()}}setTimeout(s,t)})}const hM={[kh]:kh,[zh]:Vh,[Hh]:Hh,[Ea]:Gh,[Bh]:Bh,[Vh]:zh,[Wh]:Wh,[Gh]:Ea};class rs{addEventListener(e,t){this._listeners===void 0&&(this._listeners={});const n=this._listeners;n[e]===void 0&&(n[e]=[]),n[e].indexOf(t)===-1&&n[e].push(t)}hasEventListener(e,t){const n=this._listeners;return n===void 0?!1:n[e]!==void 0&&n[e].indexOf(t)!==-1}removeEventListener(e,t){const n=this._listeners;if(n===void 0)return;const r=n[e];if(r!==void 0){const s=r.indexOf(t);s!==-1&&r.splice(s,1)}}dispatchEvent(e){const t=this._listeners;if(t===void 0)return;const n=t[e.type];if(n!==void 0){e.target=this;const r=n.slice(0);for(let s=0,o=r.length;s<o;s++)r[s].call(this,e);e.target=null}}}const Yn=["00","01","02","03","04","05","06","07","08","09","0a","0b","0c","0d","0e","0f","10","11","12","13","14","15","16","17","18","19","1a","1b","1c","1d","1e","1f","20","21","22","23","24","25","26","27","28","29","2a","2b","2c","2d","2e","2f","30","31","32","33","34","35","36","37","38","39","3a","3b","3c","3d","3e","3f","40","41","42","43","44","45","46","47","48","49","4a","4b","4c","4d","4e","4f","50","51","52","53","54","55","56","57","58","59","5a","5b","5c","5d","5e","5f","60","61","62","63","64","65","66","67","68","69","6a","6b","6c","6d","6e","6f","70","71","72","73","74","75","76","77","78","79","7a","7b","7c","7d","7e","7f","80","81","82","83","84","85","86","87","88","89","8a","8b","8c","8d","8e","8f","90","91","92","93","94","95","96","97","98","99","9a","9b","9c","9d","9e","9f","a0","a1","a2","a3","a4","a5","a6","a7","a8","a9","aa","ab","ac","ad","ae","af","b0","b1","b2","b3","b4","b5","b6","b7","b8","b9","ba","bb","bc","bd","be","bf","c0","c1","c2","c3","c4","c5","c6","c7","c8","c9","ca","cb","cc","cd","ce","cf","d0","d1","d2","d3","d4","d5","d6","d7","d8","d9","da","db","dc","dd","de","df","e0","e1","e2","e3","e4","e5","e6","e7","e8","e9","ea","eb","ec","ed","ee","ef","f0","f1","f2","f3","f4","f5","f6","f7","f8","f9","fa","fb","fc","fd","fe","ff"];let ym=1234567;const _o=Math.PI/180,Ra=180/Math.PI;function Lr(){const i=Math.random()*4294967295|0,e=Math.random()*4294967295|0,t=Math.random()*4294967295|0,n=Math.random()*4294967295|0;return(Yn[i&255]+Yn[i>>8&255]+Yn[i>>16&255]+Yn[i>>24&255]+"-"+Yn[e&255]+Yn[e>>8&255]+"-"+Yn[e>>16&15|64]+Yn[e>>24&255]+"-"+Yn[t&63|128]+Yn[t>>8&255]+"-"+Yn[t>>16&255]+Yn[t>>24&255]+Yn[n&255]+Yn[n>>8&255]+Yn[n>>16&255]+Yn[n>>24&255]).toLowerCase()}function st(i,e,t){return Math.max(e,Math.min(t,i))}function ad(i,e){return(i%e+e)%e}function fM(i,e,t,n,r){return n+(i-e)*(r-n)/(t-e)}function dM(i,e,t){return i!==e?(t-i)/(e-i):0}function ga(i,e,t){return(1-t)*i+t*e}function pM(i,e,t,n){return ga(i,e,1-Math.exp(-t*n))}function mM(i,e=1){return e-Math.abs(ad(i,e*2)-e)}function gM(i,e,t){return i<=e?0:i>=t?1:(i=(i-e)/(t-e),i*i*(3-2*i))}function _M(i,e,t){return i<=e?0:i>=t?1:(i=(i-e)/(t-e),i*i*i*(i*(i*6-15)+10))}function vM(i,e){return i+Math.floor(Math.random()*(e-i+1))}function xM(i,e){return i+Math.random()*(e-i)}function yM(i){return i*(.5-Math.random())}function SM(i){i!==void 0&&(ym=i);let e=ym+=1831565813;return e=Math.imul(e^e>>>15,e|1),e^=e+Math.imul(e^e>>>7,e|61),((e^e>>>14)>>>0)/4294967296}function MM(i){return i*_o}function bM(i){return i*Ra}function EM(i){return i>0&&Number.isInteger(i)&&2**Math.round(Math.log2(i))===i}function wM(i){return Math.pow(2,Math.ceil(Math.log(i)/Math.LN2))}function z_(i){return Math.pow(2,Math.floor(Math.log(i)/Math.LN2))}function AM(i,e,t,n,r){const s=Math.cos,o=Math.sin,a=s(t/2),c=o(t/2),l=s((e+n)/2),h=o((e+n)/2),d=s((e-n)/2),f=o((e-n)/2),p=s((n-e)/2),m=o((n-e)/2);switch(r){case"XYX":i.set(a*h,c*d,c*f,a*l);break;case"YZY":i.set(c*f,a*h,c*d,a*l);break;case"ZXZ":i.set(c*d,c*f,a*h,a*l);break;case"XZX":i.set(a*h,c*m,c*p,a*l);break;case"YXY":i.set(c*p,a*h,c*m,a*l);break;case"ZYZ":i.set(c*m,c*p,a*h,a*l);break;default:Qe("MathUtils: .setQuaternionFromProperEuler() encountered an unknown order: "+r)}}function Nc(i){switch(i.constructor){case Uint32Array:return 4294967295;case Uint16Array:return 65535;case Uint8Array:case Uint8ClampedArray:return 255;case Int32Array:return 2147483647;case Int16Array:return 32767;case Int8Array:return 127;default:return}}function ld(i,e){if(e.constructor===Float32Array)return i;const t=Nc(e);if(t===void 0)throw new Error("THREE.MathUtils: Invalid component type.");return Math.max(i/t,-1)}function cd(i,e){if(e.constructor===Float32Array)return i;const t=Nc(e);if(t===void 0)throw new Error("THREE.MathUtils: Invalid component type.");return Math.round(i*t)}const H_={DEG2RAD:_o,RAD2DEG:Ra,generateUUID:Lr,clamp:st,euclideanModulo:ad,mapLinear:fM,inverseLerp:dM,lerp:ga,damp:pM,pingpong:mM,smoothstep:gM,smootherstep:_M,randInt:vM,randFloat:xM,randFloatSpread:yM,seededRandom:SM,degToRad:MM,radToDeg:bM,isPowerOfTwo:EM,ceilPowerOfTwo:wM,floorPowerOfTwo:z_,setQuaternionFromProperEuler:AM,normalize:cd,denormalize:ld};class Ue{static{this.prototype.isVector2=!0}constructor(e=0,t=0){this.x=e,this.y=t}get width(){return this.x}set width(e){this.x=e}get height(){return this.y}set height(e){this.y=e}set(e,t){return this.x=e,this.y=t,this}setScalar(e){return this.x=e,this.y=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;default:throw new Error("THREE.Vector2: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;default:throw new Error("THREE.Vector2: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y)}copy(e){return this.x=e.x,this.y=e.y,this}add(e){return this.x+=e.x,this.y+=e.y,this}addScalar(e){return this.x+=e,this.y+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this}subScalar(e){return this.x-=e,this.y-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this}multiply(e){return this.x*=e.x,this.y*=e.y,this}multiplyScalar(e){return this.x*=e,this.y*=e,this}divide(e){return this.x/=e.x,this.y/=e.y,this}divideScalar(e){return this.multiplyScalar(1/e)}applyMatrix3(e){const t=this.x,n=this.y,r=e.elements;return this.x=r[0]*t+r[3]*n+r[6],this.y=r[1]*t+r[4]*n+r[7],this}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this}clamp(e,t){return this.x=st(this.x,e.x,t.x),this.y=st(this.y,e.y,t.y),this}clampScalar(e,t){return this.x=st(this.x,e,t),this.y=st(this.y,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(st(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this}negate(){return this.x=-this.x,this.y=-this.y,this}dot(e){return this.x*e.x+this.y*e.y}cross(e){return this.x*e.y-this.y*e.x}lengthSq(){return this.x*this.x+this.y*this.y}length(){return Math.sqrt(this.x*this.x+this.y*this.y)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)}normalize(){return this.divideScalar(this.length()||1)}angle(){return Math.atan2(-this.y,-this.x)+Math.PI}angleTo(e){const t=Math.sqrt(this.lengthSq()*e.lengthSq());if(t===0)return Math.PI/2;const n=this.dot(e)/t;return Math.acos(st(n,-1,1))}distanceTo(e){return Math.sqrt(this.distanceToSquared(e))}distanceToSquared(e){const t=this.x-e.x,n=this.y-e.y;return t*t+n*n}manhattanDistanceTo(e){return Math.abs(this.x-e.x)+Math.abs(this.y-e.y)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this}equals(e){return e.x===this.x&&e.y===this.y}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this}rotateAround(e,t){const n=Math.cos(t),r=Math.sin(t),s=this.x-e.x,o=this.y-e.y;return this.x=s*n-o*r+e.x,this.y=s*r+o*n+e.y,this}random(){return this.x=Math.random(),this.y=Math.random(),this}*[Symbol.iterator](){yield this.x,yield this.y}}class Fn{constructor(e=0,t=0,n=0,r=1){this.isQuaternion=!0,this._x=e,this._y=t,this._z=n,this._w=r}static slerpFlat(e,t,n,r,s,o,a){let c=n[r+0],l=n[r+1],h=n[r+2],d=n[r+3],f=s[o+0],p=s[o+1],m=s[o+2],E=s[o+3];if(d!==E||c!==f||l!==p||h!==m){let g=c*f+l*p+h*m+d*E;g<0&&(f=-f,p=-p,m=-m,E=-E,g=-g);let _=1-a;if(g<.9995){const M=Math.acos(g),S=Math.sin(M);_=Math.sin(_*M)/S,a=Math.sin(a*M)/S,c=c*_+f*a,l=l*_+p*a,h=h*_+m*a,d=d*_+E*a}else{c=c*_+f*a,l=l*_+p*a,h=h*_+m*a,d=d*_+E*a;const M=1/Math.sqrt(c*c+l*l+h*h+d*d);c*=M,l*=M,h*=M,d*=M}}e[t]=c,e[t+1]=l,e[t+2]=h,e[t+3]=d}static multiplyQuaternionsFlat(e,t,n,r,s,o){const a=n[r],c=n[r+1],l=n[r+2],h=n[r+3],d=s[o],f=s[o+1],p=s[o+2],m=s[o+3];return e[t]=a*m+h*d+c*p-l*f,e[t+1]=c*m+h*f+l*d-a*p,e[t+2]=l*m+h*p+a*f-c*d,e[t+3]=h*m-a*d-c*f-l*p,e}get x(){return this._x}set x(e){this._x=e,this._onChangeCallback()}get y(){return this._y}set y(e){this._y=e,this._onChangeCallback()}get z(){return this._z}set z(e){this._z=e,this._onChangeCallback()}get w(){return this._w}set w(e){this._w=e,this._onChangeCallback()}set(e,t,n,r){return this._x=e,this._y=t,this._z=n,this._w=r,this._onChangeCallback(),this}clone(){return new this.constructor(this._x,this._y,this._z,this._w)}copy(e){return this._x=e.x,this._y=e.y,this._z=e.z,this._w=e.w,this._onChangeCallback(),this}setFromEuler(e,t=!0){const n=e._x,r=e._y,s=e._z,o=e._order,a=Math.cos,c=Math.sin,l=a(n/2),h=a(r/2),d=a(s/2),f=c(n/2),p=c(r/2),m=c(s/2);switch(o){case"XYZ":this._x=f*h*d+l*p*m,this._y=l*p*d-f*h*m,this._z=l*h*m+f*p*d,this._w=l*h*d-f*p*m;break;case"YXZ":this._x=f*h*d+l*p*m,this._y=l*p*d-f*h*m,this._z=l*h*m-f*p*d,this._w=l*h*d+f*p*m;break;case"ZXY":this._x=f*h*d-l*p*m,this._y=l*p*d+f*h*m,this._z=l*h*m+f*p*d,this._w=l*h*d-f*p*m;break;case"ZYX":this._x=f*h*d-l*p*m,this._y=l*p*d+f*h*m,this._z=l*h*m-f*p*d,this._w=l*h*d+f*p*m;break;case"YZX":this._x=f*h*d+l*p*m,this._y=l*p*d+f*h*m,this._z=l*h*m-f*p*d,this._w=l*h*d-f*p*m;break;case"XZY":this._x=f*h*d-l*p*m,this._y=l*p*d-f*h*m,this._z=l*h*m+f*p*d,this._w=l*h*d+f*p*m;break;default:Qe("Quaternion: .setFromEuler() encountered an unknown order: "+o)}return t===!0&&this._onChangeCallback(),this}setFromAxisAngle(e,t){const n=t/2,r=Math.sin(n);return this._x=e.x*r,this._y=e.y*r,this._z=e.z*r,this._w=Math.cos(n),this._onChangeCallback(),this}setFromRotationMatrix(e){const t=e.elements,n=t[0],r=t[4],s=t[8],o=t[1],a=t[5],c=t[9],l=t[2],h=t[6],d=t[10],f=n+a+d;if(f>0){const p=.5/Math.sqrt(f+1);this._w=.25/p,this._x=(h-c)*p,this._y=(s-l)*p,this._z=(o-r)*p}else if(n>a&&n>d){const p=2*Math.sqrt(1+n-a-d);this._w=(h-c)/p,this._x=.25*p,this._y=(r+o)/p,this._z=(s+l)/p}else if(a>d){const p=2*Math.sqrt(1+a-n-d);this._w=(s-l)/p,this._x=(r+o)/p,this._y=.25*p,this._z=(c+h)/p}else{const p=2*Math.sqrt(1+d-n-a);this._w=(o-r)/p,this._x=(s+l)/p,this._y=(c+h)/p,this._z=.25*p}return this._onChangeCallback(),this}setFromUnitVectors(e,t){let n=e.dot(t)+1;return n<1e-8?(n=0,Math.abs(e.x)>Math.abs(e.z)?(this._x=-e.y,this._y=e.x,this._z=0,this._w=n):(this._x=0,this._y=-e.z,this._z=e.y,this._w=n)):(this._x=e.y*t.z-e.z*t.y,this._y=e.z*t.x-e.x*t.z,this._z=e.x*t.y-e.y*t.x,this._w=n),this.normalize()}angleTo(e){return 2*Math.acos(Math.abs(st(this.dot(e),-1,1)))}rotateTowards(e,t){const n=this.angleTo(e);if(n===0)return this;const r=Math.min(1,t/n);return this.slerp(e,r),this}identity(){return this.set(0,0,0,1)}invert(){return this.conjugate()}conjugate(){return this._x*=-1,this._y*=-1,this._z*=-1,this._onChangeCallback(),this}dot(e){return this._x*e._x+this._y*e._y+this._z*e._z+this._w*e._w}lengthSq(){return this._x*this._x+this._y*this._y+this._z*this._z+this._w*this._w}length(){return Math.sqrt(this._x*this._x+this._y*this._y+this._z*this._z+this._w*this._w)}normalize(){let e=this.length();return e===0?(this._x=0,this._y=0,this._z=0,this._w=1):(e=1/e,this._x=this._x*e,this._y=this._y*e,this._z=this._z*e,this._w=this._w*e),this._onChangeCallback(),this}multiply(e){return this.multiplyQuaternions(this,e)}premultiply(e){return this.multiplyQuaternions(e,this)}multiplyQuaternions(e,t){const n=e._x,r=e._y,s=e._z,o=e._w,a=t._x,c=t._y,l=t._z,h=t._w;return this._x=n*h+o*a+r*l-s*c,this._y=r*h+o*c+s*a-n*l,this._z=s*h+o*l+n*c-r*a,this._w=o*h-n*a-r*c-s*l,this._onChangeCallback(),this}slerp(e,t){let n=e._x,r=e._y,s=e._z,o=e._w,a=this.dot(e);a<0&&(n=-n,r=-r,s=-s,o=-o,a=-a);let c=1-t;if(a<.9995){const l=Math.acos(a),h=Math.sin(l);c=Math.sin(c*l)/h,t=Math.sin(t*l)/h,this._x=this._x*c+n*t,this._y=this._y*c+r*t,this._z=this._z*c+s*t,this._w=this._w*c+o*t,this._onChangeCallback()}else this._x=this._x*c+n*t,this._y=this._y*c+r*t,this._z=this._z*c+s*t,this._w=this._w*c+o*t,this.normalize();return this}slerpQuaternions(e,t,n){return this.copy(e).slerp(t,n)}random(){const e=2*Math.PI*Math.random(),t=2*Math.PI*Math.random(),n=Math.random(),r=Math.sqrt(1-n),s=Math.sqrt(n);return this.set(r*Math.sin(e),r*Math.cos(e),s*Math.sin(t),s*Math.cos(t))}equals(e){return e._x===this._x&&e._y===this._y&&e._z===this._z&&e._w===this._w}fromArray(e,t=0){return this._x=e[t],this._y=e[t+1],this._z=e[t+2],this._w=e[t+3],this._onChangeCallback(),this}toArray(e=[],t=0){return e[t]=this._x,e[t+1]=this._y,e[t+2]=this._z,e[t+3]=this._w,e}fromBufferAttribute(e,t){return this._x=e.getX(t),this._y=e.getY(t),this._z=e.getZ(t),this._w=e.getW(t),this._onChangeCallback(),this}toJSON(){return this.toArray()}_onChange(e){return this._onChangeCallback=e,this}_onChangeCallback(){}*[Symbol.iterator](){yield this._x,yield this._y,yield this._z,yield this._w}}class H{static{this.prototype.isVector3=!0}constructor(e=0,t=0,n=0){this.x=e,this.y=t,this.z=n}set(e,t,n){return n===void 0&&(n=this.z),this.x=e,this.y=t,this.z=n,this}setScalar(e){return this.x=e,this.y=e,this.z=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setZ(e){return this.z=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;case 2:this.z=t;break;default:throw new Error("THREE.Vector3: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;case 2:return this.z;default:throw new Error("THREE.Vector3: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y,this.z)}copy(e){return this.x=e.x,this.y=e.y,this.z=e.z,this}add(e){return this.x+=e.x,this.y+=e.y,this.z+=e.z,this}addScalar(e){return this.x+=e,this.y+=e,this.z+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this.z=e.z+t.z,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this.z+=e.z*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this.z-=e.z,this}subScalar(e){return this.x-=e,this.y-=e,this.z-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this.z=e.z-t.z,this}multiply(e){return this.x*=e.x,this.y*=e.y,this.z*=e.z,this}multiplyScalar(e){return this.x*=e,this.y*=e,this.z*=e,this}multiplyVectors(e,t){return this.x=e.x*t.x,this.y=e.y*t.y,this.z=e.z*t.z,this}applyEuler(e){return this.applyQuaternion(Sm.setFromEuler(e))}applyAxisAngle(e,t){return this.applyQuaternion(Sm.setFromAxisAngle(e,t))}applyMatrix3(e){const t=this.x,n=this.y,r=this.z,s=e.elements;return this.x=s[0]*t+s[3]*n+s[6]*r,this.y=s[1]*t+s[4]*n+s[7]*r,this.z=s[2]*t+s[5]*n+s[8]*r,this}applyNormalMatrix(e){return this.applyMatrix3(e).normalize()}applyMatrix4(e){const t=this.x,n=this.y,r=this.z,s=e.elements,o=1/(s[3]*t+s[7]*n+s[11]*r+s[15]);return this.x=(s[0]*t+s[4]*n+s[8]*r+s[12])*o,this.y=(s[1]*t+s[5]*n+s[9]*r+s[13])*o,this.z=(s[2]*t+s[6]*n+s[10]*r+s[14])*o,this}applyQuaternion(e){const t=this.x,n=this.y,r=this.z,s=e.x,o=e.y,a=e.z,c=e.w,l=2*(o*r-a*n),h=2*(a*t-s*r),d=2*(s*n-o*t);return this.x=t+c*l+o*d-a*h,this.y=n+c*h+a*l-s*d,this.z=r+c*d+s*h-o*l,this}project(e){return this.applyMatrix4(e.matrixWorldInverse).applyMatrix4(e.projectionMatrix)}unproject(e){return this.applyMatrix4(e.projectionMatrixInverse).applyMatrix4(e.matrixWorld)}transformDirection(e){const t=this.x,n=this.y,r=this.z,s=e.elements;return this.x=s[0]*t+s[4]*n+s[8]*r,this.y=s[1]*t+s[5]*n+s[9]*r,this.z=s[2]*t+s[6]*n+s[10]*r,this.normalize()}divide(e){return this.x/=e.x,this.y/=e.y,this.z/=e.z,this}divideScalar(e){return this.multiplyScalar(1/e)}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this.z=Math.min(this.z,e.z),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this.z=Math.max(this.z,e.z),this}clamp(e,t){return this.x=st(this.x,e.x,t.x),this.y=st(this.y,e.y,t.y),this.z=st(this.z,e.z,t.z),this}clampScalar(e,t){return this.x=st(this.x,e,t),this.y=st(this.y,e,t),this.z=st(this.z,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(st(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this.z=Math.floor(this.z),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this.z=Math.ceil(this.z),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this.z=Math.round(this.z),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this.z=Math.trunc(this.z),this}negate(){return this.x=-this.x,this.y=-this.y,this.z=-this.z,this}dot(e){return this.x*e.x+this.y*e.y+this.z*e.z}lengthSq(){return this.x*this.x+this.y*this.y+this.z*this.z}length(){return Math.sqrt(this.x*this.x+this.y*this.y+this.z*this.z)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)+Math.abs(this.z)}normalize(){return this.divideScalar(this.length()||1)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this.z+=(e.z-this.z)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this.z=e.z+(t.z-e.z)*n,this}cross(e){return this.crossVectors(this,e)}crossVectors(e,t){const n=e.x,r=e.y,s=e.z,o=t.x,a=t.y,c=t.z;return this.x=r*c-s*a,this.y=s*o-n*c,this.z=n*a-r*o,this}projectOnVector(e){const t=e.lengthSq();if(t===0)return this.set(0,0,0);const n=e.dot(this)/t;return this.copy(e).multiplyScalar(n)}projectOnPlane(e){return Uu.copy(this).projectOnVector(e),this.sub(Uu)}reflect(e){return this.sub(Uu.copy(e).multiplyScalar(2*this.dot(e)))}angleTo(e){const t=Math.sqrt(this.lengthSq()*e.lengthSq());if(t===0)return Math.PI/2;const n=this.dot(e)/t;return Math.acos(st(n,-1,1))}distanceTo(e){return Math.sqrt(this.distanceToSquared(e))}distanceToSquared(e){const t=this.x-e.x,n=this.y-e.y,r=this.z-e.z;return t*t+n*n+r*r}manhattanDistanceTo(e){return Math.abs(this.x-e.x)+Math.abs(this.y-e.y)+Math.abs(this.z-e.z)}setFromSpherical(e){return this.setFromSphericalCoords(e.radius,e.phi,e.theta)}setFromSphericalCoords(e,t,n){const r=Math.sin(t)*e;return this.x=r*Math.sin(n),this.y=Math.cos(t)*e,this.z=r*Math.cos(n),this}setFromCylindrical(e){return this.setFromCylindricalCoords(e.radius,e.theta,e.y)}setFromCylindricalCoords(e,t,n){return this.x=e*Math.sin(t),this.y=n,this.z=e*Math.cos(t),this}setFromMatrixPosition(e){const t=e.elements;return this.x=t[12],this.y=t[13],this.z=t[14],this}setFromMatrixScale(e){const t=this.setFromMatrixColumn(e,0).length(),n=this.setFromMatrixColumn(e,1).length(),r=this.setFromMatrixColumn(e,2).length();return this.x=t,this.y=n,this.z=r,this}setFromMatrixColumn(e,t){return this.fromArray(e.elements,t*4)}setFromMatrix3Column(e,t){return this.fromArray(e.elements,t*3)}setFromEuler(e){return this.x=e._x,this.y=e._y,this.z=e._z,this}setFromColor(e){return this.x=e.r,this.y=e.g,this.z=e.b,this}equals(e){return e.x===this.x&&e.y===this.y&&e.z===this.z}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this.z=e[t+2],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e[t+2]=this.z,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this.z=e.getZ(t),this}random(){return this.x=Math.random(),this.y=Math.random(),this.z=Math.random(),this}randomDirection(){const e=Math.random()*Math.PI*2,t=Math.random()*2-1,n=Math.sqrt(1-t*t);return this.x=n*Math.cos(e),this.y=t,this.z=n*Math.sin(e),this}*[Symbol.iterator](){yield this.x,yield this.y,yield this.z}}const Uu=new H,Sm=new Fn;class at{static{this.prototype.isMatrix3=!0}constructor(e,t,n,r,s,o,a,c,l){this.elements=[1,0,0,0,1,0,0,0,1],e!==void 0&&this.set(e,t,n,r,s,o,a,c,l)}set(e,t,n,r,s,o,a,c,l){const h=this.elements;return h[0]=e,h[1]=r,h[2]=a,h[3]=t,h[4]=s,h[5]=c,h[6]=n,h[7]=o,h[8]=l,this}identity(){return this.set(1,0,0,0,1,0,0,0,1),this}copy(e){const t=this.elements,n=e.elements;return t[0]=n[0],t[1]=n[1],t[2]=n[2],t[3]=n[3],t[4]=n[4],t[5]=n[5],t[6]=n[6],t[7]=n[7],t[8]=n[8],this}extractBasis(e,t,n){return e.setFromMatrix3Column(this,0),t.setFromMatrix3Column(this,1),n.setFromMatrix3Column(this,2),this}setFromMatrix4(e){const t=e.elements;return this.set(t[0],t[4],t[8],t[1],t[5],t[9],t[2],t[6],t[10]),this}multiply(e){return this.multiplyMatrices(this,e)}premultiply(e){return this.multiplyMatrices(e,this)}multiplyMatrices(e,t){const n=e.elements,r=t.elements,s=this.elements,o=n[0],a=n[3],c=n[6],l=n[1],h=n[4],d=n[7],f=n[2],p=n[5],m=n[8],E=r[0],g=r[3],_=r[6],M=r[1],S=r[4],b=r[7],C=r[2],R=r[5],v=r[8];return s[0]=o*E+a*M+c*C,s[3]=o*g+a*S+c*R,s[6]=o*_+a*b+c*v,s[1]=l*E+h*M+d*C,s[4]=l*g+h*S+d*R,s[7]=l*_+h*b+d*v,s[2]=f*E+p*M+m*C,s[5]=f*g+p*S+m*R,s[8]=f*_+p*b+m*v,this}multiplyScalar(e){const t=this.elements;return t[0]*=e,t[3]*=e,t[6]*=e,t[1]*=e,t[4]*=e,t[7]*=e,t[2]*=e,t[5]*=e,t[8]*=e,this}determinant(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8];return t*o*h-t*a*l-n*s*h+n*a*c+r*s*l-r*o*c}invert(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8],d=h*o-a*l,f=a*c-h*s,p=l*s-o*c,m=t*d+n*f+r*p;if(m===0)return this.set(0,0,0,0,0,0,0,0,0);const E=1/m;return e[0]=d*E,e[1]=(r*l-h*n)*E,e[2]=(a*n-r*o)*E,e[3]=f*E,e[4]=(h*t-r*c)*E,e[5]=(r*s-a*t)*E,e[6]=p*E,e[7]=(n*c-l*t)*E,e[8]=(o*t-n*s)*E,this}transpose(){let e;const t=this.elements;return e=t[1],t[1]=t[3],t[3]=e,e=t[2],t[2]=t[6],t[6]=e,e=t[5],t[5]=t[7],t[7]=e,this}getNormalMatrix(e){return this.setFromMatrix4(e).invert().transpose()}transposeIntoArray(e){const t=this.elements;return e[0]=t[0],e[1]=t[3],e[2]=t[6],e[3]=t[1],e[4]=t[4],e[5]=t[7],e[6]=t[2],e[7]=t[5],e[8]=t[8],this}setUvTransform(e,t,n,r,s,o,a){const c=Math.cos(s),l=Math.sin(s);return this.set(n*c,n*l,-n*(c*o+l*a)+o+e,-r*l,r*c,-r*(-l*o+c*a)+a+t,0,0,1),this}scale(e,t){return Jl("Matrix3: .scale() is deprecated. Use .makeScale() instead."),this.premultiply(Ou.makeScale(e,t)),this}rotate(e){return Jl("Matrix3: .rotate() is deprecated. Use .makeRotation() instead."),this.premultiply(Ou.makeRotation(-e)),this}translate(e,t){return Jl("Matrix3: .translate() is deprecated. Use .makeTranslation() instead."),this.premultiply(Ou.makeTranslation(e,t)),this}makeTranslation(e,t){return e.isVector2?this.set(1,0,e.x,0,1,e.y,0,0,1):this.set(1,0,e,0,1,t,0,0,1),this}makeRotation(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,-n,0,n,t,0,0,0,1),this}makeScale(e,t){return this.set(e,0,0,0,t,0,0,0,1),this}equals(e){const t=this.elements,n=e.elements;for(let r=0;r<9;r++)if(t[r]!==n[r])return!1;return!0}fromArray(e,t=0){for(let n=0;n<9;n++)this.elements[n]=e[n+t];return this}toArray(e=[],t=0){const n=this.elements;return e[t]=n[0],e[t+1]=n[1],e[t+2]=n[2],e[t+3]=n[3],e[t+4]=n[4],e[t+5]=n[5],e[t+6]=n[6],e[t+7]=n[7],e[t+8]=n[8],e}clone(){return new this.constructor().fromArray(this.elements)}}const Ou=new at,Mm=new at().set(.4123908,.3575843,.1804808,.212639,.7151687,.0721923,.0193308,.1191948,.9505322),bm=new at().set(3.2409699,-1.5373832,-.4986108,-.9692436,1.8759675,.0415551,.0556301,-.203977,1.0569715);function TM(){const i={enabled:!0,workingColorSpace:pc,spaces:{},convert:function(r,s,o){return this.enabled===!1||s===o||!s||!o||(this.spaces[s].transfer===Ft&&(r.r=Cr(r.r),r.g=Cr(r.g),r.b=Cr(r.b)),this.spaces[s].primaries!==this.spaces[o].primaries&&(r.applyMatrix3(this.spaces[s].toXYZ),r.applyMatrix3(this.spaces[o].fromXYZ)),this.spaces[o].transfer===Ft&&(r.r=vo(r.r),r.g=vo(r.g),r.b=vo(r.b))),r},workingToColorSpace:function(r,s){return this.convert(r,this.workingColorSpace,s)},colorSpaceToWorking:function(r,s){return this.convert(r,s,this.workingColorSpace)},getPrimaries:function(r){return this.spaces[r].primaries},getTransfer:function(r){return r===Kr?mc:this.spaces[r].transfer},getToneMappingMode:function(r){return this.spaces[r].outputColorSpaceConfig.toneMappingMode||"standard"},getLuminanceCoefficients:function(r,s=this.workingColorSpace){return r.fromArray(this.spaces[s].luminanceCoefficients)},define:function(r){Object.assign(this.spaces,r)},_getMatrix:function(r,s,o){return r.copy(this.spaces[o].fromXYZ).multiply(this.spaces[s].toXYZ)},_getDrawingBufferColorSpace:function(r){return this.spaces[r].outputColorSpaceConfig.drawingBufferColorSpace},_getUnpackColorSpace:function(r=this.workingColorSpace){return this.spaces[r].workingColorSpaceConfig.unpackColorSpace}},e=[.64,.33,.3,.6,.15,.06],t=[.2126,.7152,.0722],n=[.3127,.329];return i.define({[pc]:{primaries:e,whitePoint:n,transfer:mc,toXYZ:Mm,fromXYZ:bm,luminanceCoefficients:t,workingColorSpaceConfig:{unpackColorSpace:Ri},outputColorSpaceConfig:{drawingBufferColorSpace:Ri}},[Ri]:{primaries:e,whitePoint:n,transfer:Ft,toXYZ:Mm,fromXYZ:bm,luminanceCoefficients:t,outputColorSpaceConfig:{drawingBufferColorSpace:Ri}}}),i}const yt=TM();function Cr(i){return i<.04045?i*.0773993808:Math.pow(i*.9478672986+.0521327014,2.4)}function vo(i){return i<.0031308?i*12.92:1.055*Math.pow(i,.41666)-.055}let Vs;class RM{static getDataURL(e,t="image/png"){if(/^data:/i.test(e.src)||typeof HTMLCanvasElement>"u")return e.src;let n;if(e instanceof HTMLCanvasElement)n=e;else{Vs===void 0&&(Vs=gc("canvas")),Vs.width=e.width,Vs.height=e.height;const r=Vs.getContext("2d");e instanceof ImageData?r.putImageData(e,0,0):r.drawImage(e,0,0,e.width,e.height),n=Vs}return n.toDataURL(t)}static sRGBToLinear(e){if(typeof HTMLImageElement<"u"&&e instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&e instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&e instanceof ImageBitmap){const t=gc("canvas");t.width=e.width,t.height=e.height;const n=t.getContext("2d");n.drawImage(e,0,0,e.width,e.height);const r=n.getImageData(0,0,e.width,e.height),s=r.data;for(let o=0;o<s.length;o++)s[o]=Cr(s[o]/255)*255;return n.putImageData(r,0,0),t}else if(e.data){const t=e.data.slice(0);for(let n=0;n<t.length;n++)t instanceof Uint8Array||t instanceof Uint8ClampedArray?t[n]=Math.floor(Cr(t[n]/255)*255):t[n]=Cr(t[n]);return{data:t,width:e.width,height:e.height}}else return Qe("ImageUtils.sRGBToLinear(): Unsupported image type. No color space conversion applied."),e}}let CM=0;class ud{constructor(e=null){this.isTextureSource=!0,Object.defineProperty(this,"id",{value:CM++}),this.uuid=Lr(),this.data=e,this.dataReady=!0,this.version=0}getSize(e){const t=this.data;return typeof HTMLVideoElement<"u"&&t instanceof HTMLVideoElement?e.set(t.videoWidth,t.videoHeight,0):typeof VideoFrame<"u"&&t instanceof VideoFrame?e.set(t.displayWidth,t.displayHeight,0):t!==null?e.set(t.width||0,t.height||0,t.depth||0):e.set(0,0,0),e}set needsUpdate(e){e===!0&&this.version++}toJSON(e){const t=e===void 0||typeof e=="string";if(!t&&e.images[this.uuid]!==void 0)return e.images[this.uuid];const n={uuid:this.uuid,url:""},r=this.data;if(r!==null){let s;if(Array.isArray(r)){s=[];for(let o=0,a=r.length;o<a;o++)r[o].isDataTexture?s.push(Fu(r[o].image)):s.push(Fu(r[o]))}else s=Fu(r);n.url=s}return t||(e.images[this.uuid]=n),n}}function Fu(i){return typeof HTMLImageElement<"u"&&i instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&i instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&i instanceof ImageBitmap?RM.getDataURL(i):i.data?{data:Array.from(i.data),width:i.width,height:i.height,type:i.data.constructor.name}:(Qe("Texture: Unable to serialize Texture."),{})}let PM=0;const ku=new H;class ii extends rs{constructor(e=ii.DEFAULT_IMAGE,t=ii.DEFAULT_MAPPING,n=wr,r=wr,s=ci,o=Jr,a=or,c=xi,l=ii.DEFAULT_ANISOTROPY,h=Kr){super(),this.isTexture=!0,Object.defineProperty(this,"id",{value:PM++}),this.uuid=Lr(),this.name="",this.source=new ud(e),this.mipmaps=[],this.mapping=t,this.channel=0,this.wrapS=n,this.wrapT=r,this.magFilter=s,this.minFilter=o,this.anisotropy=l,this.format=a,this.internalFormat=null,this.type=c,this.offset=new Ue(0,0),this.repeat=new Ue(1,1),this.center=new Ue(0,0),this.rotation=0,this.matrixAutoUpdate=!0,this.matrix=new at,this.generateMipmaps=!0,this.mipmapsAutoUpdate=!0,this.premultiplyAlpha=!1,this.flipY=!0,this.unpackAlignment=4,this.colorSpace=h,this.userData={},this.updateRanges=[],this.version=0,this.onUpdate=null,this.renderTarget=null,this.isRenderTargetTexture=!1,this.isArrayTexture=!!(e&&e.depth&&e.depth>1),this.pmremVersion=0,this.isPMREMTexture=!1,this.normalized=!1}get width(){return this.source.getSize(ku).x}get height(){return this.source.getSize(ku).y}get depth(){return this.source.getSize(ku).z}get image(){return this.source.data}set image(e){this.source.data=e}updateMatrix(){this.matrix.setUvTransform(this.offset.x,this.offset.y,this.repeat.x,this.repeat.y,this.rotation,this.center.x,this.center.y)}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}clone(){return new this.constructor().copy(this)}copy(e){return this.name=e.name,this.source=e.source,this.mipmaps=e.mipmaps.slice(0),this.mapping=e.mapping,this.channel=e.channel,this.wrapS=e.wrapS,this.wrapT=e.wrapT,this.magFilter=e.magFilter,this.minFilter=e.minFilter,this.anisotropy=e.anisotropy,this.format=e.format,this.internalFormat=e.internalFormat,this.type=e.type,this.normalized=e.normalized,this.offset.copy(e.offset),this.repeat.copy(e.repeat),this.center.copy(e.center),this.rotation=e.rotation,this.matrixAutoUpdate=e.matrixAutoUpdate,this.matrix.copy(e.matrix),this.generateMipmaps=e.generateMipmaps,this.mipmapsAutoUpdate=e.mipmapsAutoUpdate,this.premultiplyAlpha=e.premultiplyAlpha,this.flipY=e.flipY,this.unpackAlignment=e.unpackAlignment,this.colorSpace=e.colorSpace,this.renderTarget=e.renderTarget,this.isRenderTargetTexture=e.isRenderTargetTexture,this.isPMREMTexture=e.isPMREMTexture,this.isArrayTexture=e.isArrayTexture,this.userData=JSON.parse(JSON.stringify(e.userData)),this.needsUpdate=!0,this}setValues(e){for(const t in e){const n=e[t];if(n===void 0){Qe(`Texture.setValues(): parameter '${t}' has value of undefined.`);continue}const r=this[t];if(r===void 0){Qe(`Texture.setValues(): property '${t}' does not exist.`);continue}r&&n&&r.isVector2&&n.isVector2||r&&n&&r.isVector3&&n.isVector3||r&&n&&r.isMatrix3&&n.isMatrix3?r.copy(n):this[t]=n}}toJSON(e){const t=e===void 0||typeof e=="string";if(!t&&e.textures[this.uuid]!==void 0)return e.textures[this.uuid];const n={metadata:{version:4.7,type:"Texture",generator:"Texture.toJSON"},uuid:this.uuid,name:this.name,image:this.source.toJSON(e).uuid,mapping:this.mapping,channel:this.channel,repeat:[this.repeat.x,this.repeat.y],offset:[this.offset.x,this.offset.y],center:[this.center.x,this.center.y],rotation:this.rotation,wrap:[this.wrapS,this.wrapT],format:this.format,internalFormat:this.internalFormat,type:this.type,normalized:this.normalized,colorSpace:this.colorSpace,minFilter:this.minFilter,magFilter:this.magFilter,anisotropy:this.anisotropy,flipY:this.flipY,generateMipmaps:this.generateMipmaps,mipmapsAutoUpdate:this.mipmapsAutoUpdate,premultiplyAlpha:this.premultiplyAlpha,unpackAlignment:this.unpackAlignment};return Object.keys(this.userData).length>0&&(n.userData=this.userData),t||(e.textures[this.uuid]=n),n}dispose(){this.dispatchEvent({type:"dispose"})}transformUv(e){if(this.mapping!==R_)return e;if(e.applyMatrix3(this.matrix),e.x<0||e.x>1)switch(this.wrapS){case Xh:e.x=e.x-Math.floor(e.x);break;case wr:e.x=e.x<0?0:1;break;case Yh:Math.abs(Math.floor(e.x)%2)===1?e.x=Math.ceil(e.x)-e.x:e.x=e.x-Math.floor(e.x);break}if(e.y<0||e.y>1)switch(this.wrapT){case Xh:e.y=e.y-Math.floor(e.y);break;case wr:e.y=e.y<0?0:1;break;case Yh:Math.abs(Math.floor(e.y)%2)===1?e.y=Math.ceil(e.y)-e.y:e.y=e.y-Math.floor(e.y);break}return this.flipY&&(e.y=1-e.y),e}set needsUpdate(e){e===!0&&(this.version++,this.source.needsUpdate=!0)}set needsPMREMUpdate(e){e===!0&&this.pmremVersion++}}ii.DEFAULT_IMAGE=null;ii.DEFAULT_MAPPING=R_;ii.DEFAULT_ANISOTROPY=1;class Wt{static{this.prototype.isVector4=!0}constructor(e=0,t=0,n=0,r=1){this.x=e,this.y=t,this.z=n,this.w=r}get width(){return this.z}set width(e){this.z=e}get height(){return this.w}set height(e){this.w=e}set(e,t,n,r){return this.x=e,this.y=t,this.z=n,this.w=r,this}setScalar(e){return this.x=e,this.y=e,this.z=e,this.w=e,this}setX(e){return this.x=e,this}setY(e){return this.y=e,this}setZ(e){return this.z=e,this}setW(e){return this.w=e,this}setComponent(e,t){switch(e){case 0:this.x=t;break;case 1:this.y=t;break;case 2:this.z=t;break;case 3:this.w=t;break;default:throw new Error("THREE.Vector4: index is out of range: "+e)}return this}getComponent(e){switch(e){case 0:return this.x;case 1:return this.y;case 2:return this.z;case 3:return this.w;default:throw new Error("THREE.Vector4: index is out of range: "+e)}}clone(){return new this.constructor(this.x,this.y,this.z,this.w)}copy(e){return this.x=e.x,this.y=e.y,this.z=e.z,this.w=e.w!==void 0?e.w:1,this}add(e){return this.x+=e.x,this.y+=e.y,this.z+=e.z,this.w+=e.w,this}addScalar(e){return this.x+=e,this.y+=e,this.z+=e,this.w+=e,this}addVectors(e,t){return this.x=e.x+t.x,this.y=e.y+t.y,this.z=e.z+t.z,this.w=e.w+t.w,this}addScaledVector(e,t){return this.x+=e.x*t,this.y+=e.y*t,this.z+=e.z*t,this.w+=e.w*t,this}sub(e){return this.x-=e.x,this.y-=e.y,this.z-=e.z,this.w-=e.w,this}subScalar(e){return this.x-=e,this.y-=e,this.z-=e,this.w-=e,this}subVectors(e,t){return this.x=e.x-t.x,this.y=e.y-t.y,this.z=e.z-t.z,this.w=e.w-t.w,this}multiply(e){return this.x*=e.x,this.y*=e.y,this.z*=e.z,this.w*=e.w,this}multiplyScalar(e){return this.x*=e,this.y*=e,this.z*=e,this.w*=e,this}applyMatrix4(e){const t=this.x,n=this.y,r=this.z,s=this.w,o=e.elements;return this.x=o[0]*t+o[4]*n+o[8]*r+o[12]*s,this.y=o[1]*t+o[5]*n+o[9]*r+o[13]*s,this.z=o[2]*t+o[6]*n+o[10]*r+o[14]*s,this.w=o[3]*t+o[7]*n+o[11]*r+o[15]*s,this}divide(e){return this.x/=e.x,this.y/=e.y,this.z/=e.z,this.w/=e.w,this}divideScalar(e){return this.multiplyScalar(1/e)}setAxisAngleFromQuaternion(e){this.w=2*Math.acos(e.w);const t=Math.sqrt(1-e.w*e.w);return t<1e-4?(this.x=1,this.y=0,this.z=0):(this.x=e.x/t,this.y=e.y/t,this.z=e.z/t),this}setAxisAngleFromRotationMatrix(e){let t,n,r,s;const c=e.elements,l=c[0],h=c[4],d=c[8],f=c[1],p=c[5],m=c[9],E=c[2],g=c[6],_=c[10];if(Math.abs(h-f)<.01&&Math.abs(d-E)<.01&&Math.abs(m-g)<.01){if(Math.abs(h+f)<.1&&Math.abs(d+E)<.1&&Math.abs(m+g)<.1&&Math.abs(l+p+_-3)<.1)return this.set(1,0,0,0),this;t=Math.PI;const S=(l+1)/2,b=(p+1)/2,C=(_+1)/2,R=(h+f)/4,v=(d+E)/4,A=(m+g)/4;return S>b&&S>C?S<.01?(n=0,r=.707106781,s=.707106781):(n=Math.sqrt(S),r=R/n,s=v/n):b>C?b<.01?(n=.707106781,r=0,s=.707106781):(r=Math.sqrt(b),n=R/r,s=A/r):C<.01?(n=.707106781,r=.707106781,s=0):(s=Math.sqrt(C),n=v/s,r=A/s),this.set(n,r,s,t),this}let M=Math.sqrt((g-m)*(g-m)+(d-E)*(d-E)+(f-h)*(f-h));return Math.abs(M)<.001&&(M=1),this.x=(g-m)/M,this.y=(d-E)/M,this.z=(f-h)/M,this.w=Math.acos((l+p+_-1)/2),this}setFromMatrixPosition(e){const t=e.elements;return this.x=t[12],this.y=t[13],this.z=t[14],this.w=t[15],this}min(e){return this.x=Math.min(this.x,e.x),this.y=Math.min(this.y,e.y),this.z=Math.min(this.z,e.z),this.w=Math.min(this.w,e.w),this}max(e){return this.x=Math.max(this.x,e.x),this.y=Math.max(this.y,e.y),this.z=Math.max(this.z,e.z),this.w=Math.max(this.w,e.w),this}clamp(e,t){return this.x=st(this.x,e.x,t.x),this.y=st(this.y,e.y,t.y),this.z=st(this.z,e.z,t.z),this.w=st(this.w,e.w,t.w),this}clampScalar(e,t){return this.x=st(this.x,e,t),this.y=st(this.y,e,t),this.z=st(this.z,e,t),this.w=st(this.w,e,t),this}clampLength(e,t){const n=this.length();return this.divideScalar(n||1).multiplyScalar(st(n,e,t))}floor(){return this.x=Math.floor(this.x),this.y=Math.floor(this.y),this.z=Math.floor(this.z),this.w=Math.floor(this.w),this}ceil(){return this.x=Math.ceil(this.x),this.y=Math.ceil(this.y),this.z=Math.ceil(this.z),this.w=Math.ceil(this.w),this}round(){return this.x=Math.round(this.x),this.y=Math.round(this.y),this.z=Math.round(this.z),this.w=Math.round(this.w),this}roundToZero(){return this.x=Math.trunc(this.x),this.y=Math.trunc(this.y),this.z=Math.trunc(this.z),this.w=Math.trunc(this.w),this}negate(){return this.x=-this.x,this.y=-this.y,this.z=-this.z,this.w=-this.w,this}dot(e){return this.x*e.x+this.y*e.y+this.z*e.z+this.w*e.w}lengthSq(){return this.x*this.x+this.y*this.y+this.z*this.z+this.w*this.w}length(){return Math.sqrt(this.x*this.x+this.y*this.y+this.z*this.z+this.w*this.w)}manhattanLength(){return Math.abs(this.x)+Math.abs(this.y)+Math.abs(this.z)+Math.abs(this.w)}normalize(){return this.divideScalar(this.length()||1)}setLength(e){return this.normalize().multiplyScalar(e)}lerp(e,t){return this.x+=(e.x-this.x)*t,this.y+=(e.y-this.y)*t,this.z+=(e.z-this.z)*t,this.w+=(e.w-this.w)*t,this}lerpVectors(e,t,n){return this.x=e.x+(t.x-e.x)*n,this.y=e.y+(t.y-e.y)*n,this.z=e.z+(t.z-e.z)*n,this.w=e.w+(t.w-e.w)*n,this}equals(e){return e.x===this.x&&e.y===this.y&&e.z===this.z&&e.w===this.w}fromArray(e,t=0){return this.x=e[t],this.y=e[t+1],this.z=e[t+2],this.w=e[t+3],this}toArray(e=[],t=0){return e[t]=this.x,e[t+1]=this.y,e[t+2]=this.z,e[t+3]=this.w,e}fromBufferAttribute(e,t){return this.x=e.getX(t),this.y=e.getY(t),this.z=e.getZ(t),this.w=e.getW(t),this}random(){return this.x=Math.random(),this.y=Math.random(),this.z=Math.random(),this.w=Math.random(),this}*[Symbol.iterator](){yield this.x,yield this.y,yield this.z,yield this.w}}class LM extends rs{constructor(e=1,t=1,n={}){super(),n=Object.assign({generateMipmaps:!1,internalFormat:null,minFilter:ci,depthBuffer:!0,stencilBuffer:!1,resolveColorBuffer:!0,resolveDepthBuffer:!0,resolveStencilBuffer:!0,storeMultisampledColorBuffer:!0,storeMultisampledDepthBuffer:!0,storeMultisampledStencilBuffer:!0,depthTexture:null,samples:0,count:1,depth:1,multiview:!1,useArrayDepthTexture:!1},n),this.isRenderTarget=!0,this.width=e,this.height=t,this.depth=n.depth,this.scissor=new Wt(0,0,e,t),this.scissorTest=!1,this.viewport=new Wt(0,0,e,t),this.textures=[];const r=n.count;for(let s=0;s<r;s++)this.textures[s]=new ii({width:e,height:t,depth:n.depth}),this.textures[s].isRenderTargetTexture=!0,this.textures[s].renderTarget=this;this._setTextureOptions(n),this.depthBuffer=n.depthBuffer,this.stencilBuffer=n.stencilBuffer,this.resolveColorBuffer=n.resolveColorBuffer,this.resolveDepthBuffer=n.resolveDepthBuffer,this.resolveStencilBuffer=n.resolveStencilBuffer,this.storeMultisampledColorBuffer=n.storeMultisampledColorBuffer,this.storeMultisampledDepthBuffer=n.storeMultisampledDepthBuffer,this.storeMultisampledStencilBuffer=n.storeMultisampledStencilBuffer,this._depthTexture=null,this.depthTexture=n.depthTexture,this.samples=n.samples,this.multiview=n.multiview,this.useArrayDepthTexture=n.useArrayDepthTexture}_setTextureOptions(e={}){const t={minFilter:ci,generateMipmaps:!1,flipY:!1,internalFormat:null};e.mapping!==void 0&&(t.mapping=e.mapping),e.wrapS!==void 0&&(t.wrapS=e.wrapS),e.wrapT!==void 0&&(t.wrapT=e.wrapT),e.wrapR!==void 0&&(t.wrapR=e.wrapR),e.magFilter!==void 0&&(t.magFilter=e.magFilter),e.minFilter!==void 0&&(t.minFilter=e.minFilter),e.format!==void 0&&(t.format=e.format),e.type!==void 0&&(t.type=e.type),e.anisotropy!==void 0&&(t.anisotropy=e.anisotropy),e.colorSpace!==void 0&&(t.colorSpace=e.colorSpace),e.flipY!==void 0&&(t.flipY=e.flipY),e.generateMipmaps!==void 0&&(t.generateMipmaps=e.generateMipmaps),e.mipmapsAutoUpdate!==void 0&&(t.mipmapsAutoUpdate=e.mipmapsAutoUpdate),e.internalFormat!==void 0&&(t.internalFormat=e.internalFormat);for(let n=0;n<this.textures.length;n++)this.textures[n].setValues(t)}get texture(){return this.textures[0]}set texture(e){this.textures[0]=e}set depthTexture(e){this._depthTexture!==null&&this._depthTexture.renderTarget===this&&(this._depthTexture.renderTarget=null),e!==null&&e.renderTarget===null&&(e.renderTarget=this),this._depthTexture=e}get depthTexture(){return this._depthTexture}setSize(e,t,n=1){if(this.width!==e||this.height!==t||this.depth!==n){this.width=e,this.height=t,this.depth=n;for(let r=0,s=this.textures.length;r<s;r++)this.textures[r].image.width=e,this.textures[r].image.height=t,this.textures[r].image.depth=n,this.textures[r].isData3DTexture!==!0&&(this.textures[r].isArrayTexture=this.textures[r].image.depth>1);this.dispose()}this.viewport.set(0,0,e,t),this.scissor.set(0,0,e,t)}clone(){return new this.constructor().copy(this)}copy(e){this.width=e.width,this.height=e.height,this.depth=e.depth,this.scissor.copy(e.scissor),this.scissorTest=e.scissorTest,this.viewport.copy(e.viewport),this.textures.length=0;for(let t=0,n=e.textures.length;t<n;t++){this.textures[t]=e.textures[t].clone(),this.textures[t].isRenderTargetTexture=!0,this.textures[t].renderTarget=this;const r=Object.assign({},e.textures[t].image);this.textures[t].source=new ud(r)}if(this.depthBuffer=e.depthBuffer,this.stencilBuffer=e.stencilBuffer,this.resolveColorBuffer=e.resolveColorBuffer,this.resolveDepthBuffer=e.resolveDepthBuffer,this.resolveStencilBuffer=e.resolveStencilBuffer,this.storeMultisampledColorBuffer=e.storeMultisampledColorBuffer,this.storeMultisampledDepthBuffer=e.storeMultisampledDepthBuffer,this.storeMultisampledStencilBuffer=e.storeMultisampledStencilBuffer,e.depthTexture!==null)if(e.depthTexture.renderTarget===e){const t=e.depthTexture.clone();t.renderTarget=null,this.depthTexture=t}else this.depthTexture=e.depthTexture;else this.depthTexture=null;return this.samples=e.samples,this.multiview=e.multiview,this.useArrayDepthTexture=e.useArrayDepthTexture,this}dispose(){this.dispatchEvent({type:"dispose"})}}class ar extends LM{constructor(e=1,t=1,n={}){super(e,t,n),this.isWebGLRenderTarget=!0}}class G_ extends ii{constructor(e=null,t=1,n=1,r=1){super(null),this.isDataArrayTexture=!0,this.image={data:e,width:t,height:n,depth:r},this.magFilter=Vn,this.minFilter=Vn,this.wrapR=wr,this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1,this.layerUpdates=new Set}copy(e){return super.copy(e),this.wrapR=e.wrapR,this}addLayerUpdate(e){this.layerUpdates.add(e)}clearLayerUpdates(){this.layerUpdates.clear()}}class DM extends ii{constructor(e=null,t=1,n=1,r=1){super(null),this.isData3DTexture=!0,this.image={data:e,width:t,height:n,depth:r},this.magFilter=Vn,this.minFilter=Vn,this.wrapR=wr,this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1}copy(e){return super.copy(e),this.wrapR=e.wrapR,this}}class St{static{this.prototype.isMatrix4=!0}constructor(e,t,n,r,s,o,a,c,l,h,d,f,p,m,E,g){this.elements=[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1],e!==void 0&&this.set(e,t,n,r,s,o,a,c,l,h,d,f,p,m,E,g)}set(e,t,n,r,s,o,a,c,l,h,d,f,p,m,E,g){const _=this.elements;return _[0]=e,_[4]=t,_[8]=n,_[12]=r,_[1]=s,_[5]=o,_[9]=a,_[13]=c,_[2]=l,_[6]=h,_[10]=d,_[14]=f,_[3]=p,_[7]=m,_[11]=E,_[15]=g,this}identity(){return this.set(1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1),this}clone(){return new St().fromArray(this.elements)}copy(e){const t=this.elements,n=e.elements;return t[0]=n[0],t[1]=n[1],t[2]=n[2],t[3]=n[3],t[4]=n[4],t[5]=n[5],t[6]=n[6],t[7]=n[7],t[8]=n[8],t[9]=n[9],t[10]=n[10],t[11]=n[11],t[12]=n[12],t[13]=n[13],t[14]=n[14],t[15]=n[15],this}copyPosition(e){const t=this.elements,n=e.elements;return t[12]=n[12],t[13]=n[13],t[14]=n[14],this}setFromMatrix3(e){const t=e.elements;return this.set(t[0],t[3],t[6],0,t[1],t[4],t[7],0,t[2],t[5],t[8],0,0,0,0,1),this}extractBasis(e,t,n){return this.determinantAffine()===0?(e.set(1,0,0),t.set(0,1,0),n.set(0,0,1),this):(e.setFromMatrixColumn(this,0),t.setFromMatrixColumn(this,1),n.setFromMatrixColumn(this,2),this)}makeBasis(e,t,n){return this.set(e.x,t.x,n.x,0,e.y,t.y,n.y,0,e.z,t.z,n.z,0,0,0,0,1),this}extractRotation(e){if(e.determinantAffine()===0)return this.identity();const t=this.elements,n=e.elements,r=1/Ws.setFromMatrixColumn(e,0).length(),s=1/Ws.setFromMatrixColumn(e,1).length(),o=1/Ws.setFromMatrixColumn(e,2).length();return t[0]=n[0]*r,t[1]=n[1]*r,t[2]=n[2]*r,t[3]=0,t[4]=n[4]*s,t[5]=n[5]*s,t[6]=n[6]*s,t[7]=0,t[8]=n[8]*o,t[9]=n[9]*o,t[10]=n[10]*o,t[11]=0,t[12]=0,t[13]=0,t[14]=0,t[15]=1,this}makeRotationFromEuler(e){const t=this.elements,n=e.x,r=e.y,s=e.z,o=Math.cos(n),a=Math.sin(n),c=Math.cos(r),l=Math.sin(r),h=Math.cos(s),d=Math.sin(s);if(e.order==="XYZ"){const f=o*h,p=o*d,m=a*h,E=a*d;t[0]=c*h,t[4]=-c*d,t[8]=l,t[1]=p+m*l,t[5]=f-E*l,t[9]=-a*c,t[2]=E-f*l,t[6]=m+p*l,t[10]=o*c}else if(e.order==="YXZ"){const f=c*h,p=c*d,m=l*h,E=l*d;t[0]=f+E*a,t[4]=m*a-p,t[8]=o*l,t[1]=o*d,t[5]=o*h,t[9]=-a,t[2]=p*a-m,t[6]=E+f*a,t[10]=o*c}else if(e.order==="ZXY"){const f=c*h,p=c*d,m=l*h,E=l*d;t[0]=f-E*a,t[4]=-o*d,t[8]=m+p*a,t[1]=p+m*a,t[5]=o*h,t[9]=E-f*a,t[2]=-o*l,t[6]=a,t[10]=o*c}else if(e.order==="ZYX"){const f=o*h,p=o*d,m=a*h,E=a*d;t[0]=c*h,t[4]=m*l-p,t[8]=f*l+E,t[1]=c*d,t[5]=E*l+f,t[9]=p*l-m,t[2]=-l,t[6]=a*c,t[10]=o*c}else if(e.order==="YZX"){const f=o*c,p=o*l,m=a*c,E=a*l;t[0]=c*h,t[4]=E-f*d,t[8]=m*d+p,t[1]=d,t[5]=o*h,t[9]=-a*h,t[2]=-l*h,t[6]=p*d+m,t[10]=f-E*d}else if(e.order==="XZY"){const f=o*c,p=o*l,m=a*c,E=a*l;t[0]=c*h,t[4]=-d,t[8]=l*h,t[1]=f*d+E,t[5]=o*h,t[9]=p*d-m,t[2]=m*d-p,t[6]=a*h,t[10]=E*d+f}return t[3]=0,t[7]=0,t[11]=0,t[12]=0,t[13]=0,t[14]=0,t[15]=1,this}makeRotationFromQuaternion(e){return this.compose(IM,e,NM)}lookAt(e,t,n){const r=this.elements;return gi.subVectors(e,t),gi.lengthSq()===0&&(gi.z=1),gi.normalize(),Hr.crossVectors(n,gi),Hr.lengthSq()===0&&(Math.abs(n.z)===1?gi.x+=1e-4:gi.z+=1e-4,gi.normalize(),Hr.crossVectors(n,gi)),Hr.normalize(),el.crossVectors(gi,Hr),r[0]=Hr.x,r[4]=el.x,r[8]=gi.x,r[1]=Hr.y,r[5]=el.y,r[9]=gi.y,r[2]=Hr.z,r[6]=el.z,r[10]=gi.z,this}multiply(e){return this.multiplyMatrices(this,e)}premultiply(e){return this.multiplyMatrices(e,this)}multiplyMatrices(e,t){const n=e.elements,r=t.elements,s=this.elements,o=n[0],a=n[4],c=n[8],l=n[12],h=n[1],d=n[5],f=n[9],p=n[13],m=n[2],E=n[6],g=n[10],_=n[14],M=n[3],S=n[7],b=n[11],C=n[15],R=r[0],v=r[4],A=r[8],B=r[12],D=r[1],O=r[5],W=r[9],j=r[13],F=r[2],Y=r[6],ie=r[10],$=r[14],re=r[3],ne=r[7],K=r[11],se=r[15];return s[0]=o*R+a*D+c*F+l*re,s[4]=o*v+a*O+c*Y+l*ne,s[8]=o*A+a*W+c*ie+l*K,s[12]=o*B+a*j+c*$+l*se,s[1]=h*R+d*D+f*F+p*re,s[5]=h*v+d*O+f*Y+p*ne,s[9]=h*A+d*W+f*ie+p*K,s[13]=h*B+d*j+f*$+p*se,s[2]=m*R+E*D+g*F+_*re,s[6]=m*v+E*O+g*Y+_*ne,s[10]=m*A+E*W+g*ie+_*K,s[14]=m*B+E*j+g*$+_*se,s[3]=M*R+S*D+b*F+C*re,s[7]=M*v+S*O+b*Y+C*ne,s[11]=M*A+S*W+b*ie+C*K,s[15]=M*B+S*j+b*$+C*se,this}multiplyScalar(e){const t=this.elements;return t[0]*=e,t[4]*=e,t[8]*=e,t[12]*=e,t[1]*=e,t[5]*=e,t[9]*=e,t[13]*=e,t[2]*=e,t[6]*=e,t[10]*=e,t[14]*=e,t[3]*=e,t[7]*=e,t[11]*=e,t[15]*=e,this}determinant(){const e=this.elements,t=e[0],n=e[4],r=e[8],s=e[12],o=e[1],a=e[5],c=e[9],l=e[13],h=e[2],d=e[6],f=e[10],p=e[14],m=e[3],E=e[7],g=e[11],_=e[15],M=c*p-l*f,S=a*p-l*d,b=a*f-c*d,C=o*p-l*h,R=o*f-c*h,v=o*d-a*h;return t*(E*M-g*S+_*b)-n*(m*M-g*C+_*R)+r*(m*S-E*C+_*v)-s*(m*b-E*R+g*v)}determinantAffine(){const e=this.elements,t=e[0],n=e[4],r=e[8],s=e[1],o=e[5],a=e[9],c=e[2],l=e[6],h=e[10];return t*(o*h-a*l)-n*(s*h-a*c)+r*(s*l-o*c)}transpose(){const e=this.elements;let t;return t=e[1],e[1]=e[4],e[4]=t,t=e[2],e[2]=e[8],e[8]=t,t=e[6],e[6]=e[9],e[9]=t,t=e[3],e[3]=e[12],e[12]=t,t=e[7],e[7]=e[13],e[13]=t,t=e[11],e[11]=e[14],e[14]=t,this}setPosition(e,t,n){const r=this.elements;return e.isVector3?(r[12]=e.x,r[13]=e.y,r[14]=e.z):(r[12]=e,r[13]=t,r[14]=n),this}invert(){const e=this.elements,t=e[0],n=e[1],r=e[2],s=e[3],o=e[4],a=e[5],c=e[6],l=e[7],h=e[8],d=e[9],f=e[10],p=e[11],m=e[12],E=e[13],g=e[14],_=e[15],M=t*a-n*o,S=t*c-r*o,b=t*l-s*o,C=n*c-r*a,R=n*l-s*a,v=r*l-s*c,A=h*E-d*m,B=h*g-f*m,D=h*_-p*m,O=d*g-f*E,W=d*_-p*E,j=f*_-p*g,F=M*j-S*W+b*O+C*D-R*B+v*A;if(F===0)return this.set(0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0);const Y=1/F;return e[0]=(a*j-c*W+l*O)*Y,e[1]=(r*W-n*j-s*O)*Y,e[2]=(E*v-g*R+_*C)*Y,e[3]=(f*R-d*v-p*C)*Y,e[4]=(c*D-o*j-l*B)*Y,e[5]=(t*j-r*D+s*B)*Y,e[6]=(g*b-m*v-_*S)*Y,e[7]=(h*v-f*b+p*S)*Y,e[8]=(o*W-a*D+l*A)*Y,e[9]=(n*D-t*W-s*A)*Y,e[10]=(m*R-E*b+_*M)*Y,e[11]=(d*b-h*R-p*M)*Y,e[12]=(a*B-o*O-c*A)*Y,e[13]=(t*O-n*B+r*A)*Y,e[14]=(E*S-m*C-g*M)*Y,e[15]=(h*C-d*S+f*M)*Y,this}scale(e){const t=this.elements,n=e.x,r=e.y,s=e.z;return t[0]*=n,t[4]*=r,t[8]*=s,t[1]*=n,t[5]*=r,t[9]*=s,t[2]*=n,t[6]*=r,t[10]*=s,t[3]*=n,t[7]*=r,t[11]*=s,this}getMaxScaleOnAxis(){const e=this.elements,t=e[0]*e[0]+e[1]*e[1]+e[2]*e[2],n=e[4]*e[4]+e[5]*e[5]+e[6]*e[6],r=e[8]*e[8]+e[9]*e[9]+e[10]*e[10];return Math.sqrt(Math.max(t,n,r))}makeTranslation(e,t,n){return e.isVector3?this.set(1,0,0,e.x,0,1,0,e.y,0,0,1,e.z,0,0,0,1):this.set(1,0,0,e,0,1,0,t,0,0,1,n,0,0,0,1),this}makeRotationX(e){const t=Math.cos(e),n=Math.sin(e);return this.set(1,0,0,0,0,t,-n,0,0,n,t,0,0,0,0,1),this}makeRotationY(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,0,n,0,0,1,0,0,-n,0,t,0,0,0,0,1),this}makeRotationZ(e){const t=Math.cos(e),n=Math.sin(e);return this.set(t,-n,0,0,n,t,0,0,0,0,1,0,0,0,0,1),this}makeRotationAxis(e,t){const n=Math.cos(t),r=Math.sin(t),s=1-n,o=e.x,a=e.y,c=e.z,l=s*o,h=s*a;return this.set(l*o+n,l*a-r*c,l*c+r*a,0,l*a+r*c,h*a+n,h*c-r*o,0,l*c-r*a,h*c+r*o,s*c*c+n,0,0,0,0,1),this}makeScale(e,t,n){return this.set(e,0,0,0,0,t,0,0,0,0,n,0,0,0,0,1),this}makeShear(e,t,n,r,s,o){return this.set(1,n,s,0,e,1,o,0,t,r,1,0,0,0,0,1),this}compose(e,t,n){const r=this.elements,s=t._x,o=t._y,a=t._z,c=t._w,l=s+s,h=o+o,d=a+a,f=s*l,p=s*h,m=s*d,E=o*h,g=o*d,_=a*d,M=c*l,S=c*h,b=c*d,C=n.x,R=n.y,v=n.z;return r[0]=(1-(E+_))*C,r[1]=(p+b)*C,r[2]=(m-S)*C,r[3]=0,r[4]=(p-b)*R,r[5]=(1-(f+_))*R,r[6]=(g+M)*R,r[7]=0,r[8]=(m+S)*v,r[9]=(g-M)*v,r[10]=(1-(f+E))*v,r[11]=0,r[12]=e.x,r[13]=e.y,r[14]=e.z,r[15]=1,this}decompose(e,t,n){const r=this.elements;e.x=r[12],e.y=r[13],e.z=r[14];const s=this.determinantAffine();if(s===0)return n.set(1,1,1),t.identity(),this;let o=Ws.set(r[0],r[1],r[2]).length();const a=Ws.set(r[4],r[5],r[6]).length(),c=Ws.set(r[8],r[9],r[10]).length();s<0&&(o=-o),Oi.copy(this);const l=1/o,h=1/a,d=1/c;return Oi.elements[0]*=l,Oi.elements[1]*=l,Oi.elements[2]*=l,Oi.elements[4]*=h,Oi.elements[5]*=h,Oi.elements[6]*=h,Oi.elements[8]*=d,Oi.elements[9]*=d,Oi.elements[10]*=d,t.setFromRotationMatrix(Oi),n.x=o,n.y=a,n.z=c,this}makePerspective(e,t,n,r,s,o,a=Wi,c=!1){const l=this.elements,h=2*s/(t-e),d=2*s/(n-r),f=(t+e)/(t-e),p=(n+r)/(n-r);let m,E;if(c)m=s/(o-s),E=o*s/(o-s);else if(a===Wi)m=-(o+s)/(o-s),E=-2*o*s/(o-s);else if(a===Ta)m=-o/(o-s),E=-o*s/(o-s);else throw new Error("THREE.Matrix4.makePerspective(): Invalid coordinate system: "+a);return l[0]=h,l[4]=0,l[8]=f,l[12]=0,l[1]=0,l[5]=d,l[9]=p,l[13]=0,l[2]=0,l[6]=0,l[10]=m,l[14]=E,l[3]=0,l[7]=0,l[11]=-1,l[15]=0,this}makeOrthographic(e,t,n,r,s,o,a=Wi,c=!1){const l=this.elements,h=2/(t-e),d=2/(n-r),f=-(t+e)/(t-e),p=-(n+r)/(n-r);let m,E;if(c)m=1/(o-s),E=o/(o-s);else if(a===Wi)m=-2/(o-s),E=-(o+s)/(o-s);else if(a===Ta)m=-1/(o-s),E=-s/(o-s);else throw new Error("THREE.Matrix4.makeOrthographic(): Invalid coordinate system: "+a);return l[0]=h,l[4]=0,l[8]=0,l[12]=f,l[1]=0,l[5]=d,l[9]=0,l[13]=p,l[2]=0,l[6]=0,l[10]=m,l[14]=E,l[3]=0,l[7]=0,l[11]=0,l[15]=1,this}equals(e){const t=this.elements,n=e.elements;for(let r=0;r<16;r++)if(t[r]!==n[r])return!1;return!0}fromArray(e,t=0){for(let n=0;n<16;n++)this.elements[n]=e[n+t];return this}toArray(e=[],t=0){const n=this.elements;return e[t]=n[0],e[t+1]=n[1],e[t+2]=n[2],e[t+3]=n[3],e[t+4]=n[4],e[t+5]=n[5],e[t+6]=n[6],e[t+7]=n[7],e[t+8]=n[8],e[t+9]=n[9],e[t+10]=n[10],e[t+11]=n[11],e[t+12]=n[12],e[t+13]=n[13],e[t+14]=n[14],e[t+15]=n[15],e}}const Ws=new H,Oi=new St,IM=new H(0,0,0),NM=new H(1,1,1),Hr=new H,el=new H,gi=new H,Em=new St,wm=new Fn;class Pr{constructor(e=0,t=0,n=0,r=Pr.DEFAULT_ORDER){this.isEuler=!0,this._x=e,this._y=t,this._z=n,this._order=r}get x(){return this._x}set x(e){this._x=e,this._onChangeCallback()}get y(){return this._y}set y(e){this._y=e,this._onChangeCallback()}get z(){return this._z}set z(e){this._z=e,this._onChangeCallback()}get order(){return this._order}set order(e){this._order=e,this._onChangeCallback()}set(e,t,n,r=this._order){return this._x=e,this._y=t,this._z=n,this._order=r,this._onChangeCallback(),this}clone(){return new this.constructor(this._x,this._y,this._z,this._order)}copy(e){return this._x=e._x,this._y=e._y,this._z=e._z,this._order=e._order,this._onChangeCallback(),this}setFromRotationMatrix(e,t=this._order,n=!0){const r=e.elements,s=r[0],o=r[4],a=r[8],c=r[1],l=r[5],h=r[9],d=r[2],f=r[6],p=r[10];switch(t){case"XYZ":this._y=Math.asin(st(a,-1,1)),Math.abs(a)<.9999999?(this._x=Math.atan2(-h,p),this._z=Math.atan2(-o,s)):(this._x=Math.atan2(f,l),this._z=0);break;case"YXZ":this._x=Math.asin(-st(h,-1,1)),Math.abs(h)<.9999999?(this._y=Math.atan2(a,p),this._z=Math.atan2(c,l)):(this._y=Math.atan2(-d,s),this._z=0);break;case"ZXY":this._x=Math.asin(st(f,-1,1)),Math.abs(f)<.9999999?(this._y=Math.atan2(-d,p),this._z=Math.atan2(-o,l)):(this._y=0,this._z=Math.atan2(c,s));break;case"ZYX":this._y=Math.asin(-st(d,-1,1)),Math.abs(d)<.9999999?(this._x=Math.atan2(f,p),this._z=Math.atan2(c,s)):(this._x=0,this._z=Math.atan2(-o,l));break;case"YZX":this._z=Math.asin(st(c,-1,1)),Math.abs(c)<.9999999?(this._x=Math.atan2(-h,l),this._y=Math.atan2(-d,s)):(this._x=0,this._y=Math.atan2(a,p));break;case"XZY":this._z=Math.asin(-st(o,-1,1)),Math.abs(o)<.9999999?(this._x=Math.atan2(f,l),this._y=Math.atan2(a,s)):(this._x=Math.atan2(-h,p),this._y=0);break;default:Qe("Euler: .setFromRotationMatrix() encountered an unknown order: "+t)}return this._order=t,n===!0&&this._onChangeCallback(),this}setFromQuaternion(e,t,n){return Em.makeRotationFromQuaternion(e),this.setFromRotationMatrix(Em,t,n)}setFromVector3(e,t=this._order){return this.set(e.x,e.y,e.z,t)}reorder(e){return wm.setFromEuler(this),this.setFromQuaternion(wm,e)}equals(e){return e._x===this._x&&e._y===this._y&&e._z===this._z&&e._order===this._order}fromArray(e){return this._x=e[0],this._y=e[1],this._z=e[2],e[3]!==void 0&&(this._order=e[3]),this._onChangeCallback(),this}toArray(e=[],t=0){return e[t]=this._x,e[t+1]=this._y,e[t+2]=this._z,e[t+3]=this._order,e}_onChange(e){return this._onChangeCallback=e,this}_onChangeCallback(){}*[Symbol.iterator](){yield this._x,yield this._y,yield this._z,yield this._order}}Pr.DEFAULT_ORDER="XYZ";class hd{constructor(){this.mask=1}set(e){this.mask=(1<<e|0)>>>0}enable(e){this.mask|=1<<e|0}enableAll(){this.mask=-1}toggle(e){this.mask^=1<<e|0}disable(e){this.mask&=~(1<<e|0)}disableAll(){this.mask=0}test(e){return(this.mask&e.mask)!==0}isEnabled(e){return(this.mask&(1<<e|0))!==0}}let UM=0;const Am=new H,Xs=new Fn,vr=new St,tl=new H,Wo=new H,OM=new H,FM=new Fn,Tm=new H(1,0,0),Rm=new H(0,1,0),Cm=new H(0,0,1),Pm={type:"added"},kM={type:"removed"},Ys={type:"childadded",child:null},Bu={type:"childremoved",child:null};class on extends rs{constructor(){super(),this.isObject3D=!0,Object.defineProperty(this,"id",{value:UM++}),this.uuid=Lr(),this.name="",this.type="Object3D",this.parent=null,this.children=[],this.up=on.DEFAULT_UP.clone();const e=new H,t=new Pr,n=new Fn,r=new H(1,1,1);function s(){n.setFromEuler(t,!1)}function o(){t.setFromQuaternion(n,void 0,!1)}t._onChange(s),n._onChange(o),Object.defineProperties(this,{position:{configurable:!0,enumerable:!0,value:e},rotation:{configurable:!0,enumerable:!0,value:t},quaternion:{configurable:!0,enumerable:!0,value:n},scale:{configurable:!0,enumerable:!0,value:r},modelViewMatrix:{value:new St},normalMatrix:{value:new at}}),this.matrix=new St,this.matrixWorld=new St,this.matrixAutoUpdate=on.DEFAULT_MATRIX_AUTO_UPDATE,this.matrixWorldAutoUpdate=on.DEFAULT_MATRIX_WORLD_AUTO_UPDATE,this.matrixWorldNeedsUpdate=!1,this.layers=new hd,this.visible=!0,this.castShadow=!1,this.receiveShadow=!1,this.frustumCulled=!0,this.renderOrder=0,this.animations=[],this.customDepthMaterial=void 0,this.customDistanceMaterial=void 0,this.static=!1,this.userData={},this.pivot=null}onBeforeShadow(){}onAfterShadow(){}onBeforeRender(){}onAfterRender(){}applyMatrix4(e){this.matrixAutoUpdate&&this.updateMatrix(),this.matrix.premultiply(e),this.matrix.decompose(this.position,this.quaternion,this.scale),this.pivot!==null&&this.position.copy(this.pivot).applyMatrix4(this.matrix).sub(this.pivot)}applyQuaternion(e){return this.quaternion.premultiply(e),this}setRotationFromAxisAngle(e,t){this.quaternion.setFromAxisAngle(e,t)}setRotationFromEuler(e){this.quaternion.setFromEuler(e,!0)}setRotationFromMatrix(e){this.quaternion.setFromRotationMatrix(e)}setRotationFromQuaternion(e){this.quaternion.copy(e)}rotateOnAxis(e,t){return Xs.setFromAxisAngle(e,t),this.quaternion.multiply(Xs),this}rotateOnWorldAxis(e,t){return Xs.setFromAxisAngle(e,t),this.quaternion.premultiply(Xs),this}rotateX(e){return this.rotateOnAxis(Tm,e)}rotateY(e){return this.rotateOnAxis(Rm,e)}rotateZ(e){return this.rotateOnAxis(Cm,e)}translateOnAxis(e,t){return Am.copy(e).applyQuaternion(this.quaternion),this.position.add(Am.multiplyScalar(t)),this}translateX(e){return this.translateOnAxis(Tm,e)}translateY(e){return this.translateOnAxis(Rm,e)}translateZ(e){return this.translateOnAxis(Cm,e)}localToWorld(e){return this.updateWorldMatrix(!0,!1),e.applyMatrix4(this.matrixWorld)}worldToLocal(e){return this.updateWorldMatrix(!0,!1),e.applyMatrix4(vr.copy(this.matrixWorld).invert())}lookAt(e,t,n){e.isVector3?tl.copy(e):tl.set(e,t,n);const r=this.parent;this.updateWorldMatrix(!0,!1),Wo.setFromMatrixPosition(this.matrixWorld),this.isCamera||this.isLight?vr.lookAt(Wo,tl,this.up):vr.lookAt(tl,Wo,this.up),this.quaternion.setFromRotationMatrix(vr),r&&(vr.extractRotation(r.matrixWorld),Xs.setFromRotationMatrix(vr),this.quaternion.premultiply(Xs.invert()))}add(e){if(arguments.length>1){for(let t=0;t<arguments.length;t++)this.add(arguments[t]);return this}return e===this?(wt("Object3D.add: object can't be added as a child of itself.",e),this):(e&&e.isObject3D?(e.removeFromParent(),e.parent=this,this.children.push(e),e.dispatchEvent(Pm),Ys.child=e,this.dispatchEvent(Ys),Ys.child=null):wt("Object3D.add: object not an instance of THREE.Object3D.",e),this)}remove(e){if(arguments.length>1){for(let n=0;n<arguments.length;n++)this.remove(arguments[n]);return this}const t=this.children.indexOf(e);return t!==-1&&(e.parent=null,this.children.splice(t,1),e.dispatchEvent(kM),Bu.child=e,this.dispatchEvent(Bu),Bu.child=null),this}removeFromParent(){const e=this.parent;return e!==null&&e.remove(this),this}clear(){return this.remove(...this.children)}attach(e){return this.updateWorldMatrix(!0,!1),vr.copy(this.matrixWorld).invert(),e.parent!==null&&(e.parent.updateWorldMatrix(!0,!1),vr.multiply(e.parent.matrixWorld)),e.applyMatrix4(vr),e.removeFromParent(),e.parent=this,this.children.push(e),e.updateWorldMatrix(!1,!0),e.dispatchEvent(Pm),Ys.child=e,this.dispatchEvent(Ys),Ys.child=null,this}getObjectById(e){return this.getObjectByProperty("id",e)}getObjectByName(e){return this.getObjectByProperty("name",e)}getObjectByProperty(e,t){if(this[e]===t)return this;for(let n=0,r=this.children.length;n<r;n++){const o=this.children[n].getObjectByProperty(e,t);if(o!==void 0)return o}}getObjectsByProperty(e,t,n=[]){this[e]===t&&n.push(this);const r=this.children;for(let s=0,o=r.length;s<o;s++)r[s].getObjectsByProperty(e,t,n);return n}getWorldPosition(e){return this.updateWorldMatrix(!0,!1),e.setFromMatrixPosition(this.matrixWorld)}getWorldQuaternion(e){return this.updateWorldMatrix(!0,!1),this.matrixWorld.decompose(Wo,e,OM),e}getWorldScale(e){return this.updateWorldMatrix(!0,!1),this.matrixWorld.decompose(Wo,FM,e),e}getWorldDirection(e){this.updateWorldMatrix(!0,!1);const t=this.matrixWorld.elements;return e.set(t[8],t[9],t[10]).normalize()}raycast(){}intersectsFrustum(){return!0}traverse(e){e(this);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].traverse(e)}traverseVisible(e){if(this.visible===!1)return;e(this);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].traverseVisible(e)}traverseAncestors(e){const t=this.parent;t!==null&&(e(t),t.traverseAncestors(e))}updateMatrix(){this.matrix.compose(this.position,this.quaternion,this.scale);const e=this.pivot;if(e!==null){const t=e.x,n=e.y,r=e.z,s=this.matrix.elements;s[12]+=t-s[0]*t-s[4]*n-s[8]*r,s[13]+=n-s[1]*t-s[5]*n-s[9]*r,s[14]+=r-s[2]*t-s[6]*n-s[10]*r}this.matrixWorldNeedsUpdate=!0}updateMatrixWorld(e){this.matrixAutoUpdate&&this.updateMatrix(),(this.matrixWorldNeedsUpdate||e)&&(this.matrixWorldAutoUpdate===!0&&(this.parent===null?this.matrixWorld.copy(this.matrix):this.matrixWorld.multiplyMatrices(this.parent.matrixWorld,this.matrix)),this.matrixWorldNeedsUpdate=!1,e=!0);const t=this.children;for(let n=0,r=t.length;n<r;n++)t[n].updateMatrixWorld(e)}updateWorldMatrix(e,t,n=!1){const r=this.parent;if(e===!0&&r!==null&&r.updateWorldMatrix(!0,!1),this.matrixAutoUpdate&&this.updateMatrix(),(this.matrixWorldNeedsUpdate||n)&&(this.matrixWorldAutoUpdate===!0&&(this.parent===null?this.matrixWorld.copy(this.matrix):this.matrixWorld.multiplyMatrices(this.parent.matrixWorld,this.matrix)),this.matrixWorldNeedsUpdate=!1,n=!0),t===!0){const s=this.children;for(let o=0,a=s.length;o<a;o++)s[o].updateWorldMatrix(!1,!0,n)}}toJSON(e){const t=e===void 0||typeof e=="string",n={};t&&(e={geometries:{},materials:{},textures:{},images:{},shapes:{},skeletons:{},animations:{},nodes:{}},n.metadata={version:4.7,type:"Object",generator:"Object3D.toJSON"});const r={};r.uuid=this.uuid,r.type=this.type,r.name=this.name,r.castShadow=this.castShadow,r.receiveShadow=this.receiveShadow,r.visible=this.visible,r.frustumCulled=this.frustumCulled,r.renderOrder=this.renderOrder,r.static=this.static,r.matrixAutoUpdate=this.matrixAutoUpdate,Object.keys(this.userData).length>0&&(r.userData=this.userData),r.layers=this.layers.mask,r.matrix=this.matrix.toArray(),r.up=this.up.toArray(),this.pivot!==null&&(r.pivot=this.pivot.toArray()),this.morphTargetDictionary!==void 0&&(r.morphTargetDictionary=Object.assign({},this.morphTargetDictionary)),this.morphTargetInfluences!==void 0&&(r.morphTargetInfluences=this.morphTargetInfluences.slice()),this.isInstancedMesh&&(r.type="InstancedMesh",r.count=this.count,r.instanceMatrix=this.instanceMatrix.toJSON(),this.instanceColor!==null&&(r.instanceColor=this.instanceColor.toJSON())),this.isBatchedMesh&&(r.type="BatchedMesh",r.perObjectFrustumCulled=this.perObjectFrustumCulled,r.sortObjects=this.sortObjects,r.drawRanges=this._drawRanges,r.reservedRanges=this._reservedRanges,r.geometryInfo=this._geometryInfo.map(a=>({...a,boundingBox:a.boundingBox?a.boundingBox.toJSON():void 0,boundingSphere:a.boundingSphere?a.boundingSphere.toJSON():void 0})),r.instanceInfo=this._instanceInfo.map(a=>({...a})),r.availableInstanceIds=this._availableInstanceIds.slice(),r.availableGeometryIds=this._availableGeometryIds.slice(),r.nextIndexStart=this._nextIndexStart,r.nextVertexStart=this._nextVertexStart,r.geometryCount=this._geometryCount,r.maxInstanceCount=this._maxInstanceCount,r.maxVertexCount=this._maxVertexCount,r.maxIndexCount=this._maxIndexCount,r.geometryInitialized=this._geometryInitialized,r.matricesTexture=this._matricesTexture.toJSON(e),r.indirectTexture=this._indirectTexture.toJSON(e),this._colorsTexture!==null&&(r.colorsTexture=this._colorsTexture.toJSON(e)),this.boundingSphere!==null&&(r.boundingSphere=this.boundingSphere.toJSON()),this.boundingBox!==null&&(r.boundingBox=this.boundingBox.toJSON()));function s(a,c){return a[c.uuid]===void 0&&(a[c.uuid]=c.toJSON(e)),c.uuid}if(this.isScene)this.background&&(this.background.isColor?r.background=this.background.toJSON():this.background.isTexture&&(r.background=this.background.toJSON(e).uuid)),this.environment&&this.environment.isTexture&&this.environment.isRenderTargetTexture!==!0&&(r.environment=this.environment.toJSON(e).uuid);else if(this.isMesh||this.isLine||this.isPoints){r.geometry=s(e.geometries,this.geometry);const a=this.geometry.parameters;if(a!==void 0&&a.shapes!==void 0){const c=a.shapes;if(Array.isArray(c))for(let l=0,h=c.length;l<h;l++){const d=c[l];s(e.shapes,d)}else s(e.shapes,c)}}if(this.isSkinnedMesh&&(r.bindMode=this.bindMode,r.bindMatrix=this.bindMatrix.toArray(),this.skeleton!==void 0&&(s(e.skeletons,this.skeleton),r.skeleton=this.skeleton.uuid)),this.material!==void 0)if(Array.isArray(this.material)){const a=[];for(let c=0,l=this.material.length;c<l;c++)a.push(s(e.materials,this.material[c]));r.material=a}else r.material=s(e.materials,this.material);if(this.children.length>0){r.children=[];for(let a=0;a<this.children.length;a++)r.children.push(this.children[a].toJSON(e).object)}if(this.animations.length>0){r.animations=[];for(let a=0;a<this.animations.length;a++){const c=this.animations[a];r.animations.push(s(e.animations,c))}}if(t){const a=o(e.geometries),c=o(e.materials),l=o(e.textures),h=o(e.images),d=o(e.shapes),f=o(e.skeletons),p=o(e.animations),m=o(e.nodes);a.length>0&&(n.geometries=a),c.length>0&&(n.materials=c),l.length>0&&(n.textures=l),h.length>0&&(n.images=h),d.length>0&&(n.shapes=d),f.length>0&&(n.skeletons=f),p.length>0&&(n.animations=p),m.length>0&&(n.nodes=m)}return n.object=r,n;function o(a){const c=[];for(const l in a){const h=a[l];delete h.metadata,c.push(h)}return c}}clone(e){return new this.constructor().copy(this,e)}copy(e,t=!0){if(this.name=e.name,this.up.copy(e.up),this.position.copy(e.position),this.rotation.order=e.rotation.order,this.quaternion.copy(e.quaternion),this.scale.copy(e.scale),this.pivot=e.pivot!==null?e.pivot.clone():null,this.matrix.copy(e.matrix),this.matrixWorld.copy(e.matrixWorld),this.matrixAutoUpdate=e.matrixAutoUpdate,this.matrixWorldAutoUpdate=e.matrixWorldAutoUpdate,this.matrixWorldNeedsUpdate=e.matrixWorldNeedsUpdate,this.layers.mask=e.layers.mask,this.visible=e.visible,this.castShadow=e.castShadow,this.receiveShadow=e.receiveShadow,this.frustumCulled=e.frustumCulled,this.renderOrder=e.renderOrder,this.static=e.static,this.animations=e.animations.slice(),this.userData=JSON.parse(JSON.stringify(e.userData)),t===!0)for(let n=0;n<e.children.length;n++){const r=e.children[n];this.add(r.clone())}return this}dispose(){this.dispatchEvent({type:"dispose"})}}on.DEFAULT_UP=new H(0,1,0);on.DEFAULT_MATRIX_AUTO_UPDATE=!0;on.DEFAULT_MATRIX_WORLD_AUTO_UPDATE=!0;class uo extends on{constructor(){super(),this.isGroup=!0,this.type="Group"}}const BM={type:"move"};class zu{constructor(){this._targetRay=null,this._grip=null,this._hand=null}getHandSpace(){return this._hand===null&&(this._hand=new uo,this._hand.matrixAutoUpdate=!1,this._hand.visible=!1,this._hand.joints={},this._hand.inputState={pinching:!1}),this._hand}getTargetRaySpace(){return this._targetRay===null&&(this._targetRay=new uo,this._targetRay.matrixAutoUpdate=!1,this._targetRay.visible=!1,this._targetRay.hasLinearVelocity=!1,this._targetRay.linearVelocity=new H,this._targetRay.hasAngularVelocity=!1,this._targetRay.angularVelocity=new H),this._targetRay}getGripSpace(){return this._grip===null&&(this._grip=new uo,this._grip.matrixAutoUpdate=!1,this._grip.visible=!1,this._grip.hasLinearVelocity=!1,this._grip.linearVelocity=new H,this._grip.hasAngularVelocity=!1,this._grip.angularVelocity=new H,this._grip.eventsEnabled=!1),this._grip}dispatchEvent(e){return this._targetRay!==null&&this._targetRay.dispatchEvent(e),this._grip!==null&&this._grip.dispatchEvent(e),this._hand!==null&&this._hand.dispatchEvent(e),this}connect(e){if(e&&e.hand){const t=this._hand;if(t)for(const n of e.hand.values())this._getHandJoint(t,n)}return this.dispatchEvent({type:"connected",data:e}),this}disconnect(e){return this.dispatchEvent({type:"disconnected",data:e}),this._targetRay!==null&&(this._targetRay.visible=!1),this._grip!==null&&(this._grip.visible=!1),this._hand!==null&&(this._hand.visible=!1),this}update(e,t,n){let r=null,s=null,o=null;const a=this._targetRay,c=this._grip,l=this._hand;if(e&&t.session.visibilityState!=="visible-blurred"){if(l&&e.hand){o=!0;for(const E of e.hand.values()){const g=t.getJointPose(E,n),_=this._getHandJoint(l,E);g!==null&&(_.matrix.fromArray(g.transform.matrix),_.matrix.decompose(_.position,_.quaternion,_.scale),_.matrixWorldNeedsUpdate=!0,_.jointRadius=g.radius),_.visible=g!==null}const h=l.joints["index-finger-tip"],d=l.joints["thumb-tip"],f=h.position.distanceTo(d.position),p=.02,m=.005;l.inputState.pinching&&f>p+m?(l.inputState.pinching=!1,this.dispatchEvent({type:"pinchend",handedness:e.handedness,target:this})):!l.inputState.pinching&&f<=p-m&&(l.inputState.pinching=!0,this.dispatchEvent({type:"pinchstart",handedness:e.handedness,target:this}))}else c!==null&&e.gripSpace&&(s=t.getPose(e.gripSpace,n),s!==null&&(c.matrix.fromArray(s.transform.matrix),c.matrix.decompose(c.position,c.quaternion,c.scale),c.matrixWorldNeedsUpdate=!0,s.linearVelocity?(c.hasLinearVelocity=!0,c.linearVelocity.copy(s.linearVelocity)):c.hasLinearVelocity=!1,s.angularVelocity?(c.hasAngularVelocity=!0,c.angularVelocity.copy(s.angularVelocity)):c.hasAngularVelocity=!1,c.eventsEnabled&&c.dispatchEvent({type:"gripUpdated",data:e,target:this})));a!==null&&(r=t.getPose(e.targetRaySpace,n),r===null&&s!==null&&(r=s),r!==null&&(a.matrix.fromArray(r.transform.matrix),a.matrix.decompose(a.position,a.quaternion,a.scale),a.matrixWorldNeedsUpdate=!0,r.linearVelocity?(a.hasLinearVelocity=!0,a.linearVelocity.copy(r.linearVelocity)):a.hasLinearVelocity=!1,r.angularVelocity?(a.hasAngularVelocity=!0,a.angularVelocity.copy(r.angularVelocity)):a.hasAngularVelocity=!1,this.dispatchEvent(BM)))}return a!==null&&(a.visible=r!==null),c!==null&&(c.visible=s!==null),l!==null&&(l.visible=o!==null),this}_getHandJoint(e,t){if(e.joints[t.jointName]===void 0){const n=new uo;n.matrixAutoUpdate=!1,n.visible=!1,e.joints[t.jointName]=n,e.add(n)}return e.joints[t.jointName]}}const V_={aliceblue:15792383,antiquewhite:16444375,aqua:65535,aquamarine:8388564,azure:15794175,beige:16119260,bisque:16770244,black:0,blanchedalmond:16772045,blue:255,blueviolet:9055202,brown:10824234,burlywood:14596231,cadetblue:6266528,chartreuse:8388352,chocolate:13789470,coral:16744272,cornflowerblue:6591981,cornsilk:16775388,crimson:14423100,cyan:65535,darkblue:139,darkcyan:35723,darkgoldenrod:12092939,darkgray:11119017,darkgreen:25600,darkgrey:11119017,darkkhaki:12433259,darkmagenta:9109643,darkolivegreen:5597999,darkorange:16747520,darkorchid:10040012,darkred:9109504,darksalmon:15308410,darkseagreen:9419919,darkslateblue:4734347,darkslategray:3100495,darkslategrey:3100495,darkturquoise:52945,darkviolet:9699539,deeppink:16716947,deepskyblue:49151,dimgray:6908265,dimgrey:6908265,dodgerblue:2003199,firebrick:11674146,floralwhite:16775920,forestgreen:2263842,fuchsia:16711935,gainsboro:14474460,ghostwhite:16316671,gold:16766720,goldenrod:14329120,gray:8421504,green:32768,greenyellow:11403055,grey:8421504,honeydew:15794160,hotpink:16738740,indianred:13458524,indigo:4915330,ivory:16777200,khaki:15787660,lavender:15132410,lavenderblush:16773365,lawngreen:8190976,lemonchiffon:16775885,lightblue:11393254,lightcoral:15761536,lightcyan:14745599,lightgoldenrodyellow:16448210,lightgray:13882323,lightgreen:9498256,lightgrey:13882323,lightpink:16758465,lightsalmon:16752762,lightseagreen:2142890,lightskyblue:8900346,lightslategray:7833753,lightslategrey:7833753,lightsteelblue:11584734,lightyellow:16777184,lime:65280,limegreen:3329330,linen:16445670,magenta:16711935,maroon:8388608,mediumaquamarine:6737322,mediumblue:205,mediumorchid:12211667,mediumpurple:9662683,mediumseagreen:3978097,mediumslateblue:8087790,mediumspringgreen:64154,mediumturquoise:4772300,mediumvioletred:13047173,midnightblue:1644912,mintcream:16121850,mistyrose:16770273,moccasin:16770229,navajowhite:16768685,navy:128,oldlace:16643558,olive:8421376,olivedrab:7048739,orange:16753920,orangered:16729344,orchid:14315734,palegoldenrod:15657130,palegreen:10025880,paleturquoise:11529966,palevioletred:14381203,papayawhip:16773077,peachpuff:16767673,peru:13468991,pink:16761035,plum:14524637,powderblue:11591910,purple:8388736,rebeccapurple:6697881,red:16711680,rosybrown:12357519,royalblue:4286945,saddlebrown:9127187,salmon:16416882,sandybrown:16032864,seagreen:3050327,seashell:16774638,sienna:10506797,silver:12632256,skyblue:8900331,slateblue:6970061,slategray:7372944,slategrey:7372944,snow:16775930,springgreen:65407,steelblue:4620980,tan:13808780,teal:32896,thistle:14204888,tomato:16737095,turquoise:4251856,violet:15631086,wheat:16113331,white:16777215,whitesmoke:16119285,yellow:16776960,yellowgreen:10145074},Gr={h:0,s:0,l:0},nl={h:0,s:0,l:0};function Hu(i,e,t){return t<0&&(t+=1),t>1&&(t-=1),t<1/6?i+(e-i)*6*t:t<1/2?e:t<2/3?i+(e-i)*6*(2/3-t):i}class ft{constructor(e,t,n){return this.isColor=!0,this.r=1,this.g=1,this.b=1,this.set(e,t,n)}set(e,t,n){if(t===void 0&&n===void 0){const r=e;r&&r.isColor?this.copy(r):typeof r=="number"?this.setHex(r):typeof r=="string"&&this.setStyle(r)}else this.setRGB(e,t,n);return this}setScalar(e){return this.r=e,this.g=e,this.b=e,this}setHex(e,t=Ri){return e=Math.floor(e),this.r=(e>>16&255)/255,this.g=(e>>8&255)/255,this.b=(e&255)/255,yt.colorSpaceToWorking(this,t),this}setRGB(e,t,n,r=yt.workingColorSpace){return this.r=e,this.g=t,this.b=n,yt.colorSpaceToWorking(this,r),this}setHSL(e,t,n,r=yt.workingColorSpace){if(e=ad(e,1),t=st(t,0,1),n=st(n,0,1),t===0)this.r=this.g=this.b=n;else{const s=n<=.5?n*(1+t):n+t-n*t,o=2*n-s;this.r=Hu(o,s,e+1/3),this.g=Hu(o,s,e),this.b=Hu(o,s,e-1/3)}return yt.colorSpaceToWorking(this,r),this}setStyle(e,t=Ri){function n(s){s!==void 0&&parseFloat(s)<1&&Qe("Color: Alpha component of "+e+" will be ignored.")}let r;if(r=/^(\w+)\(([^\)]*)\)/.exec(e)){let s;const o=r[1],a=r[2];switch(o){case"rgb":case"rgba":if(s=/^\s*(\d+)\s*,\s*(\d+)\s*,\s*(\d+)\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setRGB(Math.min(255,parseInt(s[1],10))/255,Math.min(255,parseInt(s[2],10))/255,Math.min(255,parseInt(s[3],10))/255,t);if(s=/^\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setRGB(Math.min(100,parseFloat(s[1]))/100,Math.min(100,parseFloat(s[2]))/100,Math.min(100,parseFloat(s[3]))/100,t);break;case"hsl":case"hsla":if(s=/^\s*([+-]?(?:\d+(?:\.\d+)?|\.\d+))\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*,\s*(\d+(?:\.\d+)?|\.\d+)\%\s*(?:,\s*(\d+(?:\.\d+)?|\.\d+)\s*)?$/.exec(a))return n(s[4]),this.setHSL(parseFloat(s[1])/360,parseFloat(s[2])/100,parseFloat(s[3])/100,t);break;default:Qe("Color: Unknown color model "+e)}}else if(r=/^\#([A-Fa-f\d]+)$/.exec(e)){const s=r[1],o=s.length;if(o===3)return this.setRGB(parseInt(s.charAt(0),16)/15,parseInt(s.charAt(1),16)/15,parseInt(s.charAt(2),16)/15,t);if(o===6)return this.setHex(parseInt(s,16),t);Qe("Color: Invalid hex color "+e)}else if(e&&e.length>0)return this.setColorName(e,t);return this}setColorName(e,t=Ri){const n=V_[e.toLowerCase()];return n!==void 0?this.setHex(n,t):Qe("Color: Unknown color "+e),this}clone(){return new this.constructor(this.r,this.g,this.b)}copy(e){return this.r=e.r,this.g=e.g,this.b=e.b,this}copySRGBToLinear(e){return this.r=Cr(e.r),this.g=Cr(e.g),this.b=Cr(e.b),this}copyLinearToSRGB(e){return this.r=vo(e.r),this.g=vo(e.g),this.b=vo(e.b),this}convertSRGBToLinear(){return this.copySRGBToLinear(this),this}convertLinearToSRGB(){return this.copyLinearToSRGB(this),this}getHex(e=Ri){return yt.workingToColorSpace(qn.copy(this),e),Math.round(st(qn.r*255,0,255))*65536+Math.round(st(qn.g*255,0,255))*256+Math.round(st(qn.b*255,0,255))}getHexString(e=Ri){return("000000"+this.getHex(e).toString(16)).slice(-6)}getHSL(e,t=yt.workingColorSpace){yt.workingToColorSpace(qn.copy(this),t);const n=qn.r,r=qn.g,s=qn.b,o=Math.max(n,r,s),a=Math.min(n,r,s);let c,l;const h=(a+o)/2;if(a===o)c=0,l=0;else{const d=o-a;switch(l=h<=.5?d/(o+a):d/(2-o-a),o){case n:c=(r-s)/d+(r<s?6:0);break;case r:c=(s-n)/d+2;break;case s:c=(n-r)/d+4;break}c/=6}return e.h=c,e.s=l,e.l=h,e}getRGB(e,t=yt.workingColorSpace){return yt.workingToColorSpace(qn.copy(this),t),e.r=qn.r,e.g=qn.g,e.b=qn.b,e}getStyle(e=Ri){yt.workingToColorSpace(qn.copy(this),e);const t=qn.r,n=qn.g,r=qn.b;return e!==Ri?`color(${e} ${t.toFixed(3)} ${n.toFixed(3)} ${r.toFixed(3)})`:`rgb(${Math.round(t*255)},${Math.round(n*255)},${Math.round(r*255)})`}offsetHSL(e,t,n){return this.getHSL(Gr),this.setHSL(Gr.h+e,Gr.s+t,Gr.l+n)}add(e){return this.r+=e.r,this.g+=e.g,this.b+=e.b,this}addColors(e,t){return this.r=e.r+t.r,this.g=e.g+t.g,this.b=e.b+t.b,this}addScalar(e){return this.r+=e,this.g+=e,this.b+=e,this}sub(e){return this.r=Math.max(0,this.r-e.r),this.g=Math.max(0,this.g-e.g),this.b=Math.max(0,this.b-e.b),this}multiply(e){return this.r*=e.r,this.g*=e.g,this.b*=e.b,this}multiplyScalar(e){return this.r*=e,this.g*=e,this.b*=e,this}lerp(e,t){return this.r+=(e.r-this.r)*t,this.g+=(e.g-this.g)*t,this.b+=(e.b-this.b)*t,this}lerpColors(e,t,n){return this.r=e.r+(t.r-e.r)*n,this.g=e.g+(t.g-e.g)*n,this.b=e.b+(t.b-e.b)*n,this}lerpHSL(e,t){this.getHSL(Gr),e.getHSL(nl);const n=ga(Gr.h,nl.h,t),r=ga(Gr.s,nl.s,t),s=ga(Gr.l,nl.l,t);return this.setHSL(n,r,s),this}setFromVector3(e){return this.r=e.x,this.g=e.y,this.b=e.z,this}applyMatrix3(e){const t=this.r,n=this.g,r=this.b,s=e.elements;return this.r=s[0]*t+s[3]*n+s[6]*r,this.g=s[1]*t+s[4]*n+s[7]*r,this.b=s[2]*t+s[5]*n+s[8]*r,this}equals(e){return e.r===this.r&&e.g===this.g&&e.b===this.b}fromArray(e,t=0){return this.r=e[t],this.g=e[t+1],this.b=e[t+2],this}toArray(e=[],t=0){return e[t]=this.r,e[t+1]=this.g,e[t+2]=this.b,e}fromBufferAttribute(e,t){return this.r=e.getX(t),this.g=e.getY(t),this.b=e.getZ(t),this}toJSON(){return this.getHex()}*[Symbol.iterator](){yield this.r,yield this.g,yield this.b}}const qn=new ft;ft.NAMES=V_;let zM=class extends on{constructor(){super(),this.isScene=!0,this.type="Scene",this.background=null,this.environment=null,this.fog=null,this.backgroundBlurriness=0,this.backgroundIntensity=1,this.backgroundRotation=new Pr,this.environmentIntensity=1,this.environmentRotation=new Pr,this.overrideMaterial=null,typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("observe",{detail:this}))}copy(e,t){return super.copy(e,t),this.background=e.background!==null?e.background.clone():null,this.environment=e.environment!==null?e.environment.clone():null,this.fog=e.fog!==null?e.fog.clone():null,this.backgroundBlurriness=e.backgroundBlurriness,this.backgroundIntensity=e.backgroundIntensity,this.backgroundRotation.copy(e.backgroundRotation),this.environmentIntensity=e.environmentIntensity,this.environmentRotation.copy(e.environmentRotation),this.overrideMaterial=e.overrideMaterial!==null?e.overrideMaterial.clone():null,this.matrixAutoUpdate=e.matrixAutoUpdate,this}toJSON(e){const t=super.toJSON(e);return this.fog!==null&&(t.object.fog=this.fog.toJSON()),t.object.backgroundBlurriness=this.backgroundBlurriness,t.object.backgroundIntensity=this.backgroundIntensity,t.object.backgroundRotation=this.backgroundRotation.toArray(),t.object.environmentIntensity=this.environmentIntensity,t.object.environmentRotation=this.environmentRotation.toArray(),t}};const Fi=new H,xr=new H,Gu=new H,yr=new H,qs=new H,$s=new H,Lm=new H,Vu=new H,Wu=new H,Xu=new H,Yu=new Wt,qu=new Wt,$u=new Wt;class Pi{constructor(e=new H,t=new H,n=new H){this.a=e,this.b=t,this.c=n}static getNormal(e,t,n,r){r.subVectors(n,t),Fi.subVectors(e,t),r.cross(Fi);const s=r.lengthSq();return s>0?r.multiplyScalar(1/Math.sqrt(s)):r.set(0,0,0)}static getBarycoord(e,t,n,r,s){Fi.subVectors(r,t),xr.subVectors(n,t),Gu.subVectors(e,t);const o=Fi.dot(Fi),a=Fi.dot(xr),c=Fi.dot(Gu),l=xr.dot(xr),h=xr.dot(Gu),d=o*l-a*a;if(d===0)return s.set(0,0,0),null;const f=1/d,p=(l*c-a*h)*f,m=(o*h-a*c)*f;return s.set(1-p-m,m,p)}static containsPoint(e,t,n,r){return this.getBarycoord(e,t,n,r,yr)===null?!1:yr.x>=0&&yr.y>=0&&yr.x+yr.y<=1}static getInterpolation(e,t,n,r,s,o,a,c){return this.getBarycoord(e,t,n,r,yr)===null?(c.x=0,c.y=0,"z"in c&&(c.z=0),"w"in c&&(c.w=0),null):(c.setScalar(0),c.addScaledVector(s,yr.x),c.addScaledVector(o,yr.y),c.addScaledVector(a,yr.z),c)}static getInterpolatedAttribute(e,t,n,r,s,o){return Yu.setScalar(0),qu.setScalar(0),$u.setScalar(0),Yu.fromBufferAttribute(e,t),qu.fromBufferAttribute(e,n),$u.fromBufferAttribute(e,r),o.setScalar(0),o.addScaledVector(Yu,s.x),o.addScaledVector(qu,s.y),o.addScaledVector($u,s.z),o}static isFrontFacing(e,t,n,r){return Fi.subVectors(n,t),xr.subVectors(e,t),Fi.cross(xr).dot(r)<0}set(e,t,n){return this.a.copy(e),this.b.copy(t),this.c.copy(n),this}setFromPointsAndIndices(e,t,n,r){return this.a.copy(e[t]),this.b.copy(e[n]),this.c.copy(e[r]),this}setFromAttributeAndIndices(e,t,n,r){return this.a.fromBufferAttribute(e,t),this.b.fromBufferAttribute(e,n),this.c.fromBufferAttribute(e,r),this}clone(){return new this.constructor().copy(this)}copy(e){return this.a.copy(e.a),this.b.copy(e.b),this.c.copy(e.c),this}getArea(){return Fi.subVectors(this.c,this.b),xr.subVectors(this.a,this.b),Fi.cross(xr).length()*.5}getMidpoint(e){return e.addVectors(this.a,this.b).add(this.c).multiplyScalar(1/3)}getNormal(e){return Pi.getNormal(this.a,this.b,this.c,e)}getPlane(e){return e.setFromCoplanarPoints(this.a,this.b,this.c)}getBarycoord(e,t){return Pi.getBarycoord(e,this.a,this.b,this.c,t)}getInterpolation(e,t,n,r,s){return Pi.getInterpolation(e,this.a,this.b,this.c,t,n,r,s)}containsPoint(e){return Pi.containsPoint(e,this.a,this.b,this.c)}isFrontFacing(e){return Pi.isFrontFacing(this.a,this.b,this.c,e)}intersectsBox(e){return e.intersectsTriangle(this)}closestPointToPoint(e,t){const n=this.a,r=this.b,s=this.c;let o,a;qs.subVectors(r,n),$s.subVectors(s,n),Vu.subVectors(e,n);const c=qs.dot(Vu),l=$s.dot(Vu);if(c<=0&&l<=0)return t.copy(n);Wu.subVectors(e,r);const h=qs.dot(Wu),d=$s.dot(Wu);if(h>=0&&d<=h)return t.copy(r);const f=c*d-h*l;if(f<=0&&c>=0&&h<=0&&c-h>0)return o=c/(c-h),t.copy(n).addScaledVector(qs,o);Xu.subVectors(e,s);const p=qs.dot(Xu),m=$s.dot(Xu);if(m>=0&&p<=m)return t.copy(s);const E=p*l-c*m;if(E<=0&&l>=0&&m<=0)return a=l/(l-m),t.copy(n).addScaledVector($s,a);const g=h*m-p*d;if(g<=0&&d-h>=0&&p-m>=0)return Lm.subVectors(s,r),a=(d-h)/(d-h+(p-m)),t.copy(r).addScaledVector(Lm,a);const _=1/(g+E+f);return o=E*_,a=f*_,t.copy(n).addScaledVector(qs,o).addScaledVector($s,a)}equals(e){return e.a.equals(this.a)&&e.b.equals(this.b)&&e.c.equals(this.c)}}class hr{constructor(e=new H(1/0,1/0,1/0),t=new H(-1/0,-1/0,-1/0)){this.isBox3=!0,this.min=e,this.max=t}set(e,t){return this.min.copy(e),this.max.copy(t),this}setFromArray(e){this.makeEmpty();for(let t=0,n=e.length;t<n;t+=3)this.expandByPoint(ki.fromArray(e,t));return this}setFromBufferAttribute(e){this.makeEmpty();for(let t=0,n=e.count;t<n;t++)this.expandByPoint(ki.fromBufferAttribute(e,t));return this}setFromPoints(e){this.makeEmpty();for(let t=0,n=e.length;t<n;t++)this.expandByPoint(e[t]);return this}setFromCenterAndSize(e,t){const n=ki.copy(t).multiplyScalar(.5);return this.min.copy(e).sub(n),this.max.copy(e).add(n),this}setFromObject(e,t=!1){return this.makeEmpty(),this.expandByObject(e,t)}clone(){return new this.constructor().copy(this)}copy(e){return this.min.copy(e.min),this.max.copy(e.max),this}makeEmpty(){return this.min.x=this.min.y=this.min.z=1/0,this.max.x=this.max.y=this.max.z=-1/0,this}isEmpty(){return this.max.x<this.min.x||this.max.y<this.min.y||this.max.z<this.min.z}getCenter(e){return this.isEmpty()?e.set(0,0,0):e.addVectors(this.min,this.max).multiplyScalar(.5)}getSize(e){return this.isEmpty()?e.set(0,0,0):e.subVectors(this.max,this.min)}expandByPoint(e){return this.min.min(e),this.max.max(e),this}expandByVector(e){return this.min.sub(e),this.max.add(e),this}expandByScalar(e){return this.min.addScalar(-e),this.max.addScalar(e),this}expandByObject(e,t=!1){e.updateWorldMatrix(!1,!1);const n=e.geometry;if(n!==void 0){const s=n.getAttribute("position");if(t===!0&&s!==void 0&&e.isInstancedMesh!==!0&&e.isBatchedMesh!==!0)for(let o=0,a=s.count;o<a;o++)e.isMesh===!0?e.getVertexPosition(o,ki):ki.fromBufferAttribute(s,o),ki.applyMatrix4(e.matrixWorld),this.expandByPoint(ki);else e.boundingBox!==void 0?(e.boundingBox===null&&e.computeBoundingBox(),il.copy(e.boundingBox)):(n.boundingBox===null&&n.computeBoundingBox(),il.copy(n.boundingBox)),il.applyMatrix4(e.matrixWorld),this.union(il)}const r=e.children;for(let s=0,o=r.length;s<o;s++)this.expandByObject(r[s],t);return this}containsPoint(e){return e.x>=this.min.x&&e.x<=this.max.x&&e.y>=this.min.y&&e.y<=this.max.y&&e.z>=this.min.z&&e.z<=this.max.z}containsBox(e){return this.min.x<=e.min.x&&e.max.x<=this.max.x&&this.min.y<=e.min.y&&e.max.y<=this.max.y&&this.min.z<=e.min.z&&e.max.z<=this.max.z}getParameter(e,t){return t.set((e.x-this.min.x)/(this.max.x-this.min.x),(e.y-this.min.y)/(this.max.y-this.min.y),(e.z-this.min.z)/(this.max.z-this.min.z))}intersectsBox(e){return e.max.x>=this.min.x&&e.min.x<=this.max.x&&e.max.y>=this.min.y&&e.min.y<=this.max.y&&e.max.z>=this.min.z&&e.min.z<=this.max.z}intersectsSphere(e){return this.clampPoint(e.center,ki),ki.distanceToSquared(e.center)<=e.radius*e.radius}intersectsPlane(e){let t,n;return e.normal.x>0?(t=e.normal.x*this.min.x,n=e.normal.x*this.max.x):(t=e.normal.x*this.max.x,n=e.normal.x*this.min.x),e.normal.y>0?(t+=e.normal.y*this.min.y,n+=e.normal.y*this.max.y):(t+=e.normal.y*this.max.y,n+=e.normal.y*this.min.y),e.normal.z>0?(t+=e.normal.z*this.min.z,n+=e.normal.z*this.max.z):(t+=e.normal.z*this.max.z,n+=e.normal.z*this.min.z),t<=-e.constant&&n>=-e.constant}intersectsTriangle(e){if(this.isEmpty())return!1;this.getCenter(Xo),rl.subVectors(this.max,Xo),Zs.subVectors(e.a,Xo),Ks.subVectors(e.b,Xo),Js.subVectors(e.c,Xo),Vr.subVectors(Ks,Zs),Wr.subVectors(Js,Ks),ls.subVectors(Zs,Js);let t=[0,-Vr.z,Vr.y,0,-Wr.z,Wr.y,0,-ls.z,ls.y,Vr.z,0,-Vr.x,Wr.z,0,-Wr.x,ls.z,0,-ls.x,-Vr.y,Vr.x,0,-Wr.y,Wr.x,0,-ls.y,ls.x,0];return!Zu(t,Zs,Ks,Js,rl)||(t=[1,0,0,0,1,0,0,0,1],!Zu(t,Zs,Ks,Js,rl))?!1:(sl.crossVectors(Vr,Wr),t=[sl.x,sl.y,sl.z],Zu(t,Zs,Ks,Js,rl))}clampPoint(e,t){return t.copy(e).clamp(this.min,this.max)}distanceToPoint(e){return this.clampPoint(e,ki).distanceTo(e)}getBoundingSphere(e){return this.isEmpty()?e.makeEmpty():(this.getCenter(e.center),e.radius=this.getSize(ki).length()*.5),e}intersect(e){return this.min.max(e.min),this.max.min(e.max),this.isEmpty()&&this.makeEmpty(),this}union(e){return this.min.min(e.min),this.max.max(e.max),this}applyMatrix4(e){return this.isEmpty()?this:(Sr[0].set(this.min.x,this.min.y,this.min.z).applyMatrix4(e),Sr[1].set(this.min.x,this.min.y,this.max.z).applyMatrix4(e),Sr[2].set(this.min.x,this.max.y,this.min.z).applyMatrix4(e),Sr[3].set(this.min.x,this.max.y,this.max.z).applyMatrix4(e),Sr[4].set(this.max.x,this.min.y,this.min.z).applyMatrix4(e),Sr[5].set(this.max.x,this.min.y,this.max.z).applyMatrix4(e),Sr[6].set(this.max.x,this.max.y,this.min.z).applyMatrix4(e),Sr[7].set(this.max.x,this.max.y,this.max.z).applyMatrix4(e),this.setFromPoints(Sr),this)}translate(e){return this.min.add(e),this.max.add(e),this}equals(e){return e.min.equals(this.min)&&e.max.equals(this.max)}toJSON(){return{min:this.min.toArray(),max:this.max.toArray()}}fromJSON(e){return this.min.fromArray(e.min),this.max.fromArray(e.max),this}}const Sr=[new H,new H,new H,new H,new H,new H,new H,new H],ki=new H,il=new hr,Zs=new H,Ks=new H,Js=new H,Vr=new H,Wr=new H,ls=new H,Xo=new H,rl=new H,sl=new H,cs=new H;function Zu(i,e,t,n,r){for(let s=0,o=i.length-3;s<=o;s+=3){cs.fromArray(i,s);const a=r.x*Math.abs(cs.x)+r.y*Math.abs(cs.y)+r.z*Math.abs(cs.z),c=e.dot(cs),l=t.dot(cs),h=n.dot(cs);if(Math.max(-Math.max(c,l,h),Math.min(c,l,h))>a)return!1}return!0}const Sn=new H,ol=new Ue;let HM=0;class Di extends rs{constructor(e,t,n=!1){if(super(),Array.isArray(e))throw new TypeError("THREE.BufferAttribute: array should be a Typed Array.");this.isBufferAttribute=!0,Object.defineProperty(this,"id",{value:HM++}),this.name="",this.array=e,this.itemSize=t,this.count=e!==void 0?e.length/t:0,this.normalized=n,this.usage=k_,this.updateRanges=[],this.gpuType=Vi,this.version=0,this._normalizationScale=e!==void 0?Nc(e):void 0}onUploadCallback(){}set needsUpdate(e){e===!0&&this.version++}setUsage(e){return this.usage=e,this}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}copy(e){return this.name=e.name,this.array=new e.array.constructor(e.array),this.itemSize=e.itemSize,this.count=e.count,this.normalized=e.normalized,this.usage=e.usage,this.gpuType=e.gpuType,this._normalizationScale=e._normalizationScale,this}copyAt(e,t,n){e*=this.itemSize,n*=t.itemSize;for(let r=0,s=this.itemSize;r<s;r++)this.array[e+r]=t.array[n+r];return this}copyArray(e){return this.array.set(e),this}applyMatrix3(e){if(this.itemSize===2)for(let t=0,n=this.count;t<n;t++)ol.fromBufferAttribute(this,t),ol.applyMatrix3(e),this.setXY(t,ol.x,ol.y);else if(this.itemSize===3)for(let t=0,n=this.count;t<n;t++)Sn.fromBufferAttribute(this,t),Sn.applyMatrix3(e),this.setXYZ(t,Sn.x,Sn.y,Sn.z);return this}applyMatrix4(e){for(let t=0,n=this.count;t<n;t++)Sn.fromBufferAttribute(this,t),Sn.applyMatrix4(e),this.setXYZ(t,Sn.x,Sn.y,Sn.z);return this}applyNormalMatrix(e){for(let t=0,n=this.count;t<n;t++)Sn.fromBufferAttribute(this,t),Sn.applyNormalMatrix(e),this.setXYZ(t,Sn.x,Sn.y,Sn.z);return this}transformDirection(e){for(let t=0,n=this.count;t<n;t++)Sn.fromBufferAttribute(this,t),Sn.transformDirection(e),this.setXYZ(t,Sn.x,Sn.y,Sn.z);return this}set(e,t=0){return this.array.set(e,t),this}getComponent(e,t){let n=this.array[e*this.itemSize+t];return this.normalized&&(n=this._denormalize(n)),n}setComponent(e,t,n){return this.normalized&&(n=this._normalize(n)),this.array[e*this.itemSize+t]=n,this}getX(e){let t=this.array[e*this.itemSize];return this.normalized&&(t=this._denormalize(t)),t}setX(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize]=t,this}getY(e){let t=this.array[e*this.itemSize+1];return this.normalized&&(t=this._denormalize(t)),t}setY(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+1]=t,this}getZ(e){let t=this.array[e*this.itemSize+2];return this.normalized&&(t=this._denormalize(t)),t}setZ(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+2]=t,this}getW(e){let t=this.array[e*this.itemSize+3];return this.normalized&&(t=this._denormalize(t)),t}setW(e,t){return this.normalized&&(t=this._normalize(t)),this.array[e*this.itemSize+3]=t,this}setXY(e,t,n){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n)),this.array[e+0]=t,this.array[e+1]=n,this}setXYZ(e,t,n,r){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r)),this.array[e+0]=t,this.array[e+1]=n,this.array[e+2]=r,this}setXYZW(e,t,n,r,s){return e*=this.itemSize,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r),s=this._normalize(s)),this.array[e+0]=t,this.array[e+1]=n,this.array[e+2]=r,this.array[e+3]=s,this}onUpload(e){return this.onUploadCallback=e,this}clone(){return new this.constructor(this.array,this.itemSize).copy(this)}toJSON(){const e={itemSize:this.itemSize,type:this.array.constructor.name,array:Array.from(this.array),normalized:this.normalized};return e.name=this.name,e.usage=this.usage,e.gpuType=this.gpuType,e}dispose(){this.dispatchEvent({type:"dispose"})}_denormalize(e){const t=this._normalizationScale;return t!==void 0?Math.max(e/t,-1):ld(e,this.array)}_normalize(e){const t=this._normalizationScale;return t!==void 0?Math.round(e*t):cd(e,this.array)}}class W_ extends Di{constructor(e,t,n){super(new Uint16Array(e),t,n)}}class X_ extends Di{constructor(e,t,n){super(new Uint32Array(e),t,n)}}class gt extends Di{constructor(e,t,n){super(new Float32Array(e),t,n)}}const GM=new hr,Yo=new H,Ku=new H;class Dr{constructor(e=new H,t=-1){this.isSphere=!0,this.center=e,this.radius=t}set(e,t){return this.center.copy(e),this.radius=t,this}setFromPoints(e,t){const n=this.center;t!==void 0?n.copy(t):GM.setFromPoints(e).getCenter(n);let r=0;for(let s=0,o=e.length;s<o;s++)r=Math.max(r,n.distanceToSquared(e[s]));return this.radius=Math.sqrt(r),this}copy(e){return this.center.copy(e.center),this.radius=e.radius,this}isEmpty(){return this.radius<0}makeEmpty(){return this.center.set(0,0,0),this.radius=-1,this}containsPoint(e){return e.distanceToSquared(this.center)<=this.radius*this.radius}distanceToPoint(e){return e.distanceTo(this.center)-this.radius}intersectsSphere(e){const t=this.radius+e.radius;return e.center.distanceToSquared(this.center)<=t*t}intersectsBox(e){return e.intersectsSphere(this)}intersectsPlane(e){return Math.abs(e.distanceToPoint(this.center))<=this.radius}clampPoint(e,t){const n=this.center.distanceToSquared(e);return t.copy(e),n>this.radius*this.radius&&(t.sub(this.center).normalize(),t.multiplyScalar(this.radius).add(this.center)),t}getBoundingBox(e){return this.isEmpty()?(e.makeEmpty(),e):(e.set(this.center,this.center),e.expandByScalar(this.radius),e)}applyMatrix4(e){return this.center.applyMatrix4(e),this.radius=this.radius*e.getMaxScaleOnAxis(),this}translate(e){return this.center.add(e),this}expandByPoint(e){if(this.isEmpty())return this.center.copy(e),this.radius=0,this;Yo.subVectors(e,this.center);const t=Yo.lengthSq();if(t>this.radius*this.radius){const n=Math.sqrt(t),r=(n-this.radius)*.5;this.center.addScaledVector(Yo,r/n),this.radius+=r}return this}union(e){return e.isEmpty()?this:this.isEmpty()?(this.copy(e),this):(this.center.equals(e.center)===!0?this.radius=Math.max(this.radius,e.radius):(Ku.subVectors(e.center,this.center).setLength(e.radius),this.expandByPoint(Yo.copy(e.center).add(Ku)),this.expandByPoint(Yo.copy(e.center).sub(Ku))),this)}equals(e){return e.center.equals(this.center)&&e.radius===this.radius}clone(){return new this.constructor().copy(this)}toJSON(){return{radius:this.radius,center:this.center.toArray()}}fromJSON(e){return this.radius=e.radius,this.center.fromArray(e.center),this}}let VM=0;const Ei=new St,Ju=new on,js=new H,_i=new hr,qo=new hr,Un=new H;class Xt extends rs{constructor(){super(),this.isBufferGeometry=!0,Object.defineProperty(this,"id",{value:VM++}),this.uuid=Lr(),this.name="",this.type="BufferGeometry",this.index=null,this.indirect=null,this.indirectOffset=0,this.attributes={},this.morphAttributes={},this.morphTargetsRelative=!1,this.groups=[],this.boundingBox=null,this.boundingSphere=null,this.drawRange={start:0,count:1/0},this.userData={},this._transformed=!1}getIndex(){return this.index}setIndex(e){return Array.isArray(e)?this.index=new(lM(e)?X_:W_)(e,1):this.index=e,this}setIndirect(e,t=0){return this.indirect=e,this.indirectOffset=t,this}getIndirect(){return this.indirect}getAttribute(e){return this.attributes[e]}setAttribute(e,t){return this.attributes[e]=t,this}deleteAttribute(e){return delete this.attributes[e],this}hasAttribute(e){return this.attributes[e]!==void 0}addGroup(e,t,n=0){this.groups.push({start:e,count:t,materialIndex:n})}clearGroups(){this.groups=[]}setDrawRange(e,t){this.drawRange.start=e,this.drawRange.count=t}applyMatrix4(e){const t=this.attributes.position;t!==void 0&&(t.applyMatrix4(e),t.needsUpdate=!0);const n=this.attributes.normal;if(n!==void 0){const s=new at().getNormalMatrix(e);n.applyNormalMatrix(s),n.needsUpdate=!0}const r=this.attributes.tangent;return r!==void 0&&(r.transformDirection(e),r.needsUpdate=!0),this.boundingBox!==null&&this.computeBoundingBox(),this.boundingSphere!==null&&this.computeBoundingSphere(),this._transformed=!0,this}applyQuaternion(e){return Ei.makeRotationFromQuaternion(e),this.applyMatrix4(Ei),this}rotateX(e){return Ei.makeRotationX(e),this.applyMatrix4(Ei),this}rotateY(e){return Ei.makeRotationY(e),this.applyMatrix4(Ei),this}rotateZ(e){return Ei.makeRotationZ(e),this.applyMatrix4(Ei),this}translate(e,t,n){return Ei.makeTranslation(e,t,n),this.applyMatrix4(Ei),this}scale(e,t,n){return Ei.makeScale(e,t,n),this.applyMatrix4(Ei),this}lookAt(e){return Ju.lookAt(e),Ju.updateMatrix(),this.applyMatrix4(Ju.matrix),this}center(){return this.computeBoundingBox(),this.boundingBox.getCenter(js).negate(),this.translate(js.x,js.y,js.z),this}setFromPoints(e){const t=this.getAttribute("position");if(t===void 0){const n=[];for(let r=0,s=e.length;r<s;r++){const o=e[r];n.push(o.x,o.y,o.z||0)}this.setAttribute("position",new gt(n,3))}else{const n=Math.min(e.length,t.count);for(let r=0;r<n;r++){const s=e[r];t.setXYZ(r,s.x,s.y,s.z||0)}e.length>t.count&&Qe("BufferGeometry: Buffer size too small for points data. Use .dispose() and create a new geometry."),t.needsUpdate=!0}return this}computeBoundingBox(){this.boundingBox===null&&(this.boundingBox=new hr);const e=this.attributes.position,t=this.morphAttributes.position;if(e&&e.isGLBufferAttribute){wt("BufferGeometry.computeBoundingBox(): GLBufferAttribute requires a manual bounding box.",this),this.boundingBox.set(new H(-1/0,-1/0,-1/0),new H(1/0,1/0,1/0));return}if(e!==void 0){if(this.boundingBox.setFromBufferAttribute(e),t)for(let n=0,r=t.length;n<r;n++){const s=t[n];_i.setFromBufferAttribute(s),this.morphTargetsRelative?(Un.addVectors(this.boundingBox.min,_i.min),this.boundingBox.expandByPoint(Un),Un.addVectors(this.boundingBox.max,_i.max),this.boundingBox.expandByPoint(Un)):(this.boundingBox.expandByPoint(_i.min),this.boundingBox.expandByPoint(_i.max))}}else this.boundingBox.makeEmpty();(isNaN(this.boundingBox.min.x)||isNaN(this.boundingBox.min.y)||isNaN(this.boundingBox.min.z))&&wt('BufferGeometry.computeBoundingBox(): Computed min/max have NaN values. The "position" attribute is likely to have NaN values.',this)}computeBoundingSphere(){this.boundingSphere===null&&(this.boundingSphere=new Dr);const e=this.attributes.position,t=this.morphAttributes.position;if(e&&e.isGLBufferAttribute){wt("BufferGeometry.computeBoundingSphere(): GLBufferAttribute requires a manual bounding sphere.",this),this.boundingSphere.set(new H,1/0);return}if(e){const n=this.boundingSphere.center;if(_i.setFromBufferAttribute(e),t)for(let s=0,o=t.length;s<o;s++){const a=t[s];qo.setFromBufferAttribute(a),this.morphTargetsRelative?(Un.addVectors(_i.min,qo.min),_i.expandByPoint(Un),Un.addVectors(_i.max,qo.max),_i.expandByPoint(Un)):(_i.expandByPoint(qo.min),_i.expandByPoint(qo.max))}_i.getCenter(n);let r=0;for(let s=0,o=e.count;s<o;s++)Un.fromBufferAttribute(e,s),r=Math.max(r,n.distanceToSquared(Un));if(t)for(let s=0,o=t.length;s<o;s++){const a=t[s],c=this.morphTargetsRelative;for(let l=0,h=a.count;l<h;l++)Un.fromBufferAttribute(a,l),c&&(js.fromBufferAttribute(e,l),Un.add(js)),r=Math.max(r,n.distanceToSquared(Un))}this.boundingSphere.radius=Math.sqrt(r),isNaN(this.boundingSphere.radius)&&wt('BufferGeometry.computeBoundingSphere(): Computed radius is NaN. The "position" attribute is likely to have NaN values.',this)}}computeTangents(){const e=this.index,t=this.attributes;if(e===null||t.position===void 0||t.normal===void 0||t.uv===void 0){wt("BufferGeometry: .computeTangents() failed. Missing required attributes (index, position, normal or uv)");return}const n=t.position,r=t.normal,s=t.uv;let o=this.getAttribute("tangent");(o===void 0||o.count!==n.count)&&(o=new Di(new Float32Array(4*n.count),4),this.setAttribute("tangent",o));const a=[],c=[],l=new Uint8Array(n.count);for(let B=0;B<n.count;B++)a[B]=new H,c[B]=new H;const h=new H,d=new H,f=new H,p=new Ue,m=new Ue,E=new Ue,g=new H,_=new H;function M(B,D,O){l[B]=l[D]=l[O]=1,h.fromBufferAttribute(n,B),d.fromBufferAttribute(n,D),f.fromBufferAttribute(n,O),p.fromBufferAttribute(s,B),m.fromBufferAttribute(s,D),E.fromBufferAttribute(s,O),d.sub(h),f.sub(h),m.sub(p),E.sub(p);const W=1/(m.x*E.y-E.x*m.y);isFinite(W)&&(g.copy(d).multiplyScalar(E.y).addScaledVector(f,-m.y).multiplyScalar(W),_.copy(f).multiplyScalar(m.x).addScaledVector(d,-E.x).multiplyScalar(W),a[B].add(g),a[D].add(g),a[O].add(g),c[B].add(_),c[D].add(_),c[O].add(_))}let S=this.groups;S.length===0&&(S=[{start:0,count:e.count}]);for(let B=0,D=S.length;B<D;++B){const O=S[B],W=O.start,j=O.count;for(let F=W,Y=W+j;F<Y;F+=3)M(e.getX(F+0),e.getX(F+1),e.getX(F+2))}const b=new H,C=new H,R=new H,v=new H;function A(B){R.fromBufferAttribute(r,B),v.copy(R);const D=a[B];b.copy(D),b.sub(R.multiplyScalar(R.dot(D))).normalize(),C.crossVectors(v,D);const W=C.dot(c[B])<0?-1:1;o.setXYZW(B,b.x,b.y,b.z,W)}for(let B=0,D=n.count;B<D;++B)l[B]&&A(B);this._transformed=!0}computeVertexNormals(){const e=this.index,t=this.getAttribute("position");if(t!==void 0){let n=this.getAttribute("normal");if(n===void 0||n.count!==t.count)n=new Di(new Float32Array(t.count*3),3),this.setAttribute("normal",n);else for(let f=0,p=n.count;f<p;f++)n.setXYZ(f,0,0,0);const r=new H,s=new H,o=new H,a=new H,c=new H,l=new H,h=new H,d=new H;if(e)for(let f=0,p=e.count;f<p;f+=3){const m=e.getX(f+0),E=e.getX(f+1),g=e.getX(f+2);r.fromBufferAttribute(t,m),s.fromBufferAttribute(t,E),o.fromBufferAttribute(t,g),h.subVectors(o,s),d.subVectors(r,s),h.cross(d),a.fromBufferAttribute(n,m),c.fromBufferAttribute(n,E),l.fromBufferAttribute(n,g),a.add(h),c.add(h),l.add(h),n.setXYZ(m,a.x,a.y,a.z),n.setXYZ(E,c.x,c.y,c.z),n.setXYZ(g,l.x,l.y,l.z)}else for(let f=0,p=t.count;f<p;f+=3)r.fromBufferAttribute(t,f+0),s.fromBufferAttribute(t,f+1),o.fromBufferAttribute(t,f+2),h.subVectors(o,s),d.subVectors(r,s),h.cross(d),n.setXYZ(f+0,h.x,h.y,h.z),n.setXYZ(f+1,h.x,h.y,h.z),n.setXYZ(f+2,h.x,h.y,h.z);this.normalizeNormals(),n.needsUpdate=!0}}normalizeNormals(){const e=this.attributes.normal;for(let t=0,n=e.count;t<n;t++)Un.fromBufferAttribute(e,t),Un.normalize(),e.setXYZ(t,Un.x,Un.y,Un.z)}toNonIndexed(){function e(a,c){const l=a.array,h=a.itemSize,d=a.normalized,f=new l.constructor(c.length*h);let p=0,m=0;for(let E=0,g=c.length;E<g;E++){a.isInterleavedBufferAttribute?p=c[E]*a.data.stride+a.offset:p=c[E]*h;for(let _=0;_<h;_++)f[m++]=l[p++]}return new Di(f,h,d)}if(this.index===null)return Qe("BufferGeometry.toNonIndexed(): BufferGeometry is already non-indexed."),this;const t=new Xt,n=this.index.array,r=this.attributes;for(const a in r){const c=r[a],l=e(c,n);t.setAttribute(a,l)}const s=this.morphAttributes;for(const a in s){const c=[],l=s[a];for(let h=0,d=l.length;h<d;h++){const f=l[h],p=e(f,n);c.push(p)}t.morphAttributes[a]=c}t.morphTargetsRelative=this.morphTargetsRelative;const o=this.groups;for(let a=0,c=o.length;a<c;a++){const l=o[a];t.addGroup(l.start,l.count,l.materialIndex)}return t}toJSON(){const e={metadata:{version:4.7,type:"BufferGeometry",generator:"BufferGeometry.toJSON"}};if(e.uuid=this.uuid,e.type=this.parameters!==void 0&&this._transformed===!0?"BufferGeometry":this.type,e.name=this.name,Object.keys(this.userData).length>0&&(e.userData=this.userData),this.parameters!==void 0&&this._transformed!==!0){const c=this.parameters;for(const l in c)c[l]!==void 0&&(e[l]=c[l]);return e}e.data={attributes:{}};const t=this.index;t!==null&&(e.data.index={type:t.array.constructor.name,array:Array.prototype.slice.call(t.array)});const n=this.attributes;for(const c in n){const l=n[c];e.data.attributes[c]=l.toJSON(e.data)}const r={};let s=!1;for(const c in this.morphAttributes){const l=this.morphAttributes[c],h=[];for(let d=0,f=l.length;d<f;d++){const p=l[d];h.push(p.toJSON(e.data))}h.length>0&&(r[c]=h,s=!0)}s&&(e.data.morphAttributes=r,e.data.morphTargetsRelative=this.morphTargetsRelative);const o=this.groups;o.length>0&&(e.data.groups=JSON.parse(JSON.stringify(o)));const a=this.boundingSphere;return a!==null&&(e.data.boundingSphere=a.toJSON()),e}clone(){return new this.constructor().copy(this)}copy(e){this.index=null,this.attributes={},this.morphAttributes={},this.groups=[],this.boundingBox=null,this.boundingSphere=null;const t={};this.name=e.name;const n=e.index;n!==null&&this.setIndex(n.clone());const r=e.attributes;for(const l in r){const h=r[l];this.setAttribute(l,h.clone(t))}const s=e.morphAttributes;for(const l in s){const h=[],d=s[l];for(let f=0,p=d.length;f<p;f++)h.push(d[f].clone(t));this.morphAttributes[l]=h}this.morphTargetsRelative=e.morphTargetsRelative;const o=e.groups;for(let l=0,h=o.length;l<h;l++){const d=o[l];this.addGroup(d.start,d.count,d.materialIndex)}const a=e.boundingBox;a!==null&&(this.boundingBox=a.clone());const c=e.boundingSphere;return c!==null&&(this.boundingSphere=c.clone()),this.drawRange.start=e.drawRange.start,this.drawRange.count=e.drawRange.count,this.userData=e.userData,this._transformed=e._transformed,this}dispose(){this.dispatchEvent({type:"dispose"})}}class WM{constructor(e,t){this.isInterleavedBuffer=!0,this.array=e,this.stride=t,this.count=e!==void 0?e.length/t:0,this.usage=k_,this.updateRanges=[],this.version=0,this.uuid=Lr()}onUploadCallback(){}set needsUpdate(e){e===!0&&this.version++}setUsage(e){return this.usage=e,this}addUpdateRange(e,t){this.updateRanges.push({start:e,count:t})}clearUpdateRanges(){this.updateRanges.length=0}copy(e){return this.array=new e.array.constructor(e.array),this.count=e.count,this.stride=e.stride,this.usage=e.usage,this}copyAt(e,t,n){e*=this.stride,n*=t.stride;for(let r=0,s=this.stride;r<s;r++)this.array[e+r]=t.array[n+r];return this}set(e,t=0){return this.array.set(e,t),this}clone(e){e.arrayBuffers===void 0&&(e.arrayBuffers={});const t=Dm(this.array);e.arrayBuffers[t]===void 0&&(e.arrayBuffers[t]=this.array.slice(0).buffer);const n=new this.array.constructor(e.arrayBuffers[t]),r=new this.constructor(n,this.stride);return r.setUsage(this.usage),r}onUpload(e){return this.onUploadCallback=e,this}toJSON(e){e.arrayBuffers===void 0&&(e.arrayBuffers={});const t=Dm(this.array);e.arrayBuffers[t]===void 0&&(e.arrayBuffers[t]=Array.from(new Uint32Array(this.array.slice(0).buffer)));const n={uuid:this.uuid,buffer:t,type:this.array.constructor.name,stride:this.stride};return n.usage=this.usage,n}}function Dm(i){return i.buffer._uuid===void 0&&(i.buffer._uuid=Lr()),i.byteOffset===0&&i.byteLength===i.buffer.byteLength?i.buffer._uuid:i.buffer._uuid+":"+i.byteOffset+":"+i.byteLength}const ei=new H;class Qr{constructor(e,t,n,r=!1){this.isInterleavedBufferAttribute=!0,this.name="",this.data=e,this.itemSize=t,this.offset=n,this.normalized=r,this._normalizationScale=e!==void 0?Nc(e.array):void 0}get count(){return this.data.count}get array(){return this.data.array}set needsUpdate(e){this.data.needsUpdate=e}applyMatrix4(e){for(let t=0,n=this.data.count;t<n;t++)ei.fromBufferAttribute(this,t),ei.applyMatrix4(e),this.setXYZ(t,ei.x,ei.y,ei.z);return this}applyNormalMatrix(e){for(let t=0,n=this.count;t<n;t++)ei.fromBufferAttribute(this,t),ei.applyNormalMatrix(e),this.setXYZ(t,ei.x,ei.y,ei.z);return this}transformDirection(e){for(let t=0,n=this.count;t<n;t++)ei.fromBufferAttribute(this,t),ei.transformDirection(e),this.setXYZ(t,ei.x,ei.y,ei.z);return this}getComponent(e,t){let n=this.array[e*this.data.stride+this.offset+t];return this.normalized&&(n=this._denormalize(n)),n}setComponent(e,t,n){return this.normalized&&(n=this._normalize(n)),this.data.array[e*this.data.stride+this.offset+t]=n,this}setX(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset]=t,this}setY(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+1]=t,this}setZ(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+2]=t,this}setW(e,t){return this.normalized&&(t=this._normalize(t)),this.data.array[e*this.data.stride+this.offset+3]=t,this}getX(e){let t=this.data.array[e*this.data.stride+this.offset];return this.normalized&&(t=this._denormalize(t)),t}getY(e){let t=this.data.array[e*this.data.stride+this.offset+1];return this.normalized&&(t=this._denormalize(t)),t}getZ(e){let t=this.data.array[e*this.data.stride+this.offset+2];return this.normalized&&(t=this._denormalize(t)),t}getW(e){let t=this.data.array[e*this.data.stride+this.offset+3];return this.normalized&&(t=this._denormalize(t)),t}setXY(e,t,n){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n)),this.data.array[e+0]=t,this.data.array[e+1]=n,this}setXYZ(e,t,n,r){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r)),this.data.array[e+0]=t,this.data.array[e+1]=n,this.data.array[e+2]=r,this}setXYZW(e,t,n,r,s){return e=e*this.data.stride+this.offset,this.normalized&&(t=this._normalize(t),n=this._normalize(n),r=this._normalize(r),s=this._normalize(s)),this.data.array[e+0]=t,this.data.array[e+1]=n,this.data.array[e+2]=r,this.data.array[e+3]=s,this}clone(e){if(e===void 0){_c("InterleavedBufferAttribute.clone(): Cloning an interleaved buffer attribute will de-interleave buffer data.");const t=[];for(let n=0;n<this.count;n++){const r=n*this.data.stride+this.offset;for(let s=0;s<this.itemSize;s++)t.push(this.data.array[r+s])}return new Di(new this.array.constructor(t),this.itemSize,this.normalized)}else return e.interleavedBuffers===void 0&&(e.interleavedBuffers={}),e.interleavedBuffers[this.data.uuid]===void 0&&(e.interleavedBuffers[this.data.uuid]=this.data.clone(e)),new Qr(e.interleavedBuffers[this.data.uuid],this.itemSize,this.offset,this.normalized)}toJSON(e){if(e===void 0){_c("InterleavedBufferAttribute.toJSON(): Serializing an interleaved buffer attribute will de-interleave buffer data.");const t=[];for(let n=0;n<this.count;n++){const r=n*this.data.stride+this.offset;for(let s=0;s<this.itemSize;s++)t.push(this.data.array[r+s])}return{itemSize:this.itemSize,type:this.array.constructor.name,array:t,normalized:this.normalized}}else return e.interleavedBuffers===void 0&&(e.interleavedBuffers={}),e.interleavedBuffers[this.data.uuid]===void 0&&(e.interleavedBuffers[this.data.uuid]=this.data.toJSON(e)),{isInterleavedBufferAttribute:!0,itemSize:this.itemSize,data:this.data.uuid,offset:this.offset,normalized:this.normalized}}_denormalize(e){const t=this._normalizationScale;return t!==void 0?Math.max(e/t,-1):ld(e,this.data.array)}_normalize(e){const t=this._normalizationScale;return t!==void 0?Math.round(e*t):cd(e,this.data.array)}}const ju=new H,XM=new H,YM=new at;class br{constructor(e=new H(1,0,0),t=0){this.isPlane=!0,this.normal=e,this.constant=t}set(e,t){return this.normal.copy(e),this.constant=t,this}setComponents(e,t,n,r){return this.normal.set(e,t,n),this.constant=r,this}setFromNormalAndCoplanarPoint(e,t){return this.normal.copy(e),this.constant=-t.dot(this.normal),this}setFromCoplanarPoints(e,t,n){const r=ju.subVectors(n,t).cross(XM.subVectors(e,t)).normalize();return this.setFromNormalAndCoplanarPoint(r,e),this}copy(e){return this.normal.copy(e.normal),this.constant=e.constant,this}normalize(){const e=1/this.normal.length();return this.normal.multiplyScalar(e),this.constant*=e,this}negate(){return this.constant*=-1,this.normal.negate(),this}distanceToPoint(e){return this.normal.dot(e)+this.constant}distanceToSphere(e){return this.distanceToPoint(e.center)-e.radius}projectPoint(e,t){return t.copy(e).addScaledVector(this.normal,-this.distanceToPoint(e))}intersectLine(e,t,n=!0){const r=e.delta(ju),s=this.normal.dot(r);if(s===0)return this.distanceToPoint(e.start)===0?t.copy(e.start):null;const o=-(e.start.dot(this.normal)+this.constant)/s;return n===!0&&(o<0||o>1)?null:t.copy(e.start).addScaledVector(r,o)}intersectsLine(e){const t=this.distanceToPoint(e.start),n=this.distanceToPoint(e.end);return t<0&&n>0||n<0&&t>0}intersectsBox(e){return e.intersectsPlane(this)}intersectsSphere(e){return e.intersectsPlane(this)}coplanarPoint(e){return e.copy(this.normal).multiplyScalar(-this.constant)}applyMatrix4(e,t){const n=t||YM.getNormalMatrix(e),r=this.coplanarPoint(ju).applyMatrix4(e),s=this.normal.applyMatrix3(n).normalize();return this.constant=-r.dot(s),this}translate(e){return this.constant-=e.dot(this.normal),this}equals(e){return e.normal.equals(this.normal)&&e.constant===this.constant}clone(){return new this.constructor().copy(this)}toJSON(){return{normal:this.normal.toArray(),constant:this.constant}}fromJSON(e){return this.normal.fromArray(e.normal),this.constant=e.constant,this}}let qM=0;class Cs extends rs{constructor(){super(),this.isMaterial=!0,Object.defineProperty(this,"id",{value:qM++}),this.uuid=Lr(),this.name="",this.type="Material",this.blending=ma,this.side=Es,this.vertexColors=!1,this.opacity=1,this.transparent=!1,this.alphaHash=!1,this.blendSrc=x_,this.blendDst=y_,this.blendEquation=lo,this.blendSrcAlpha=null,this.blendDstAlpha=null,this.blendEquationAlpha=null,this.blendColor=new ft(0,0,0),this.blendAlpha=0,this.depthFunc=Ea,this.depthTest=!0,this.depthWrite=!0,this.stencilWriteMask=255,this.stencilFunc=nM,this.stencilRef=0,this.stencilFuncMask=255,this.stencilFail=Nu,this.stencilZFail=Nu,this.stencilZPass=Nu,this.stencilWrite=!1,this.clippingPlanes=null,this.clipIntersection=!1,this.clipShadows=!1,this.shadowSide=null,this.colorWrite=!0,this.precision=null,this.polygonOffset=!1,this.polygonOffsetFactor=0,this.polygonOffsetUnits=0,this.dithering=!1,this.alphaToCoverage=!1,this.premultipliedAlpha=!1,this.forceSinglePass=!1,this.allowOverride=!0,this.visible=!0,this.toneMapped=!0,this.userData={},this.version=0,this._alphaTest=0}get alphaTest(){return this._alphaTest}set alphaTest(e){this._alphaTest>0!=e>0&&this.version++,this._alphaTest=e}onBeforeRender(){}onBeforeCompile(){}customProgramCacheKey(){return this.onBeforeCompile.toString()}setValues(e){if(e!==void 0)for(const t in e){const n=e[t];if(n===void 0){Qe(`Material: parameter '${t}' has value of undefined.`);continue}const r=this[t];if(r===void 0){Qe(`Material: '${t}' is not a property of THREE.${this.type}.`);continue}r&&r.isColor?r.set(n):r&&r.isVector2&&n&&n.isVector2||r&&r.isEuler&&n&&n.isEuler||r&&r.isVector3&&n&&n.isVector3?r.copy(n):this[t]=n}}toJSON(e){const t=e===void 0||typeof e=="string";t&&(e={textures:{},images:{}});const n={metadata:{version:4.7,type:"Material",generator:"Material.toJSON"}};n.uuid=this.uuid,n.type=this.type,n.blending=this.blending,n.side=this.side,n.shadowSide=this.shadowSide,n.vertexColors=this.vertexColors,n.opacity=this.opacity,n.transparent=this.transparent,n.blendSrc=this.blendSrc,n.blendDst=this.blendDst,n.blendEquation=this.blendEquation,n.blendSrcAlpha=this.blendSrcAlpha,n.blendDstAlpha=this.blendDstAlpha,n.blendEquationAlpha=this.blendEquationAlpha,n.blendColor=this.blendColor.getHex(),n.blendAlpha=this.blendAlpha,n.depthFunc=this.depthFunc,n.depthTest=this.depthTest,n.depthWrite=this.depthWrite,n.colorWrite=this.colorWrite,n.clipIntersection=this.clipIntersection,n.clipShadows=this.clipShadows,n.stencilWriteMask=this.stencilWriteMask,n.stencilFunc=this.stencilFunc,n.stencilRef=this.stencilRef,n.stencilFuncMask=this.stencilFuncMask,n.stencilFail=this.stencilFail,n.stencilZFail=this.stencilZFail,n.stencilZPass=this.stencilZPass,n.stencilWrite=this.stencilWrite,n.polygonOffset=this.polygonOffset,n.polygonOffsetFactor=this.polygonOffsetFactor,n.polygonOffsetUnits=this.polygonOffsetUnits,n.dithering=this.dithering,n.alphaTest=this.alphaTest,n.alphaHash=this.alphaHash,n.alphaToCoverage=this.alphaToCoverage,n.premultipliedAlpha=this.premultipliedAlpha,n.forceSinglePass=this.forceSinglePass,n.allowOverride=this.allowOverride,n.visible=this.visible,n.toneMapped=this.toneMapped,n.name=this.name,this.color&&this.color.isColor&&(n.color=this.color.getHex()),this.roughness!==void 0&&(n.roughness=this.roughness),this.metalness!==void 0&&(n.metalness=this.metalness),this.sheen!==void 0&&(n.sheen=this.sheen),this.sheenColor&&this.sheenColor.isColor&&(n.sheenColor=this.sheenColor.getHex()),this.sheenRoughness!==void 0&&(n.sheenRoughness=this.sheenRoughness),this.emissive&&this.emissive.isColor&&(n.emissive=this.emissive.getHex()),this.emissiveIntensity!==void 0&&(n.emissiveIntensity=this.emissiveIntensity),this.specular&&this.specular.isColor&&(n.specular=this.specular.getHex()),this.specularIntensity!==void 0&&(n.specularIntensity=this.specularIntensity),this.specularColor&&this.specularColor.isColor&&(n.specularColor=this.specularColor.getHex()),this.shininess!==void 0&&(n.shininess=this.shininess),this.clearcoat!==void 0&&(n.clearcoat=this.clearcoat),this.clearcoatRoughness!==void 0&&(n.clearcoatRoughness=this.clearcoatRoughness),this.diffuseRoughness!==void 0&&(n.diffuseRoughness=this.diffuseRoughness),this.diffuseRoughnessMap&&this.diffuseRoughnessMap.isTexture&&(n.diffuseRoughnessMap=this.diffuseRoughnessMap.toJSON(e).uuid),this.clearcoatMap&&this.clearcoatMap.isTexture&&(n.clearcoatMap=this.clearcoatMap.toJSON(e).uuid),this.clearcoatRoughnessMap&&this.clearcoatRoughnessMap.isTexture&&(n.clearcoatRoughnessMap=this.clearcoatRoughnessMap.toJSON(e).uuid),this.clearcoatNormalMap&&this.clearcoatNormalMap.isTexture&&(n.clearcoatNormalMap=this.clearcoatNormalMap.toJSON(e).uuid,n.clearcoatNormalScale=this.clearcoatNormalScale.toArray()),this.sheenColorMap&&this.sheenColorMap.isTexture&&(n.sheenColorMap=this.sheenColorMap.toJSON(e).uuid),this.sheenRoughnessMap&&this.sheenRoughnessMap.isTexture&&(n.sheenRoughnessMap=this.sheenRoughnessMap.toJSON(e).uuid),this.dispersion!==void 0&&(n.dispersion=this.dispersion),this.retroreflectivity!==void 0&&(n.retroreflectivity=this.retroreflectivity),this.iridescence!==void 0&&(n.iridescence=this.iridescence),this.iridescenceIOR!==void 0&&(n.iridescenceIOR=this.iridescenceIOR),this.iridescenceThicknessMinimum!==void 0&&(n.iridescenceThicknessMinimum=this.iridescenceThicknessMinimum),this.iridescenceThicknessMaximum!==void 0&&(n.iridescenceThicknessMaximum=this.iridescenceThicknessMaximum),this.iridescenceMap&&this.iridescenceMap.isTexture&&(n.iridescenceMap=this.iridescenceMap.toJSON(e).uuid),this.iridescenceThicknessMap&&this.iridescenceThicknessMap.isTexture&&(n.iridescenceThicknessMap=this.iridescenceThicknessMap.toJSON(e).uuid),this.anisotropy!==void 0&&(n.anisotropy=this.anisotropy),this.anisotropyRotation!==void 0&&(n.anisotropyRotation=this.anisotropyRotation),this.anisotropyMap&&this.anisotropyMap.isTexture&&(n.anisotropyMap=this.anisotropyMap.toJSON(e).uuid),this.map&&this.map.isTexture&&(n.map=this.map.toJSON(e).uuid),this.matcap&&this.matcap.isTexture&&(n.matcap=this.matcap.toJSON(e).uuid),this.alphaMap&&this.alphaMap.isTexture&&(n.alphaMap=this.alphaMap.toJSON(e).uuid),this.lightMap&&this.lightMap.isTexture&&(n.lightMap=this.lightMap.toJSON(e).uuid,n.lightMapIntensity=this.lightMapIntensity),this.aoMap&&this.aoMap.isTexture&&(n.aoMap=this.aoMap.toJSON(e).uuid,n.aoMapIntensity=this.aoMapIntensity),this.bumpMap&&this.bumpMap.isTexture&&(n.bumpMap=this.bumpMap.toJSON(e).uuid,n.bumpScale=this.bumpScale),this.normalMap&&this.normalMap.isTexture&&(n.normalMap=this.normalMap.toJSON(e).uuid,n.normalMapType=this.normalMapType,n.normalScale=this.normalScale.toArray()),this.displacementMap&&this.displacementMap.isTexture&&(n.displacementMap=this.displacementMap.toJSON(e).uuid,n.displacementScale=this.displacementScale,n.displacementBias=this.displacementBias),this.roughnessMap&&this.roughnessMap.isTexture&&(n.roughnessMap=this.roughnessMap.toJSON(e).uuid),this.metalnessMap&&this.metalnessMap.isTexture&&(n.metalnessMap=this.metalnessMap.toJSON(e).uuid),this.emissiveMap&&this.emissiveMap.isTexture&&(n.emissiveMap=this.emissiveMap.toJSON(e).uuid),this.specularMap&&this.specularMap.isTexture&&(n.specularMap=this.specularMap.toJSON(e).uuid),this.specularIntensityMap&&this.specularIntensityMap.isTexture&&(n.specularIntensityMap=this.specularIntensityMap.toJSON(e).uuid),this.specularColorMap&&this.specularColorMap.isTexture&&(n.specularColorMap=this.specularColorMap.toJSON(e).uuid),this.envMap&&this.envMap.isTexture&&(n.envMap=this.envMap.toJSON(e).uuid,this.combine!==void 0&&(n.combine=this.combine)),this.envMapRotation!==void 0&&(n.envMapRotation=this.envMapRotation.toArray()),this.envMapIntensity!==void 0&&(n.envMapIntensity=this.envMapIntensity),this.reflectivity!==void 0&&(n.reflectivity=this.reflectivity),this.refractionRatio!==void 0&&(n.refractionRatio=this.refractionRatio),this.gradientMap&&this.gradientMap.isTexture&&(n.gradientMap=this.gradientMap.toJSON(e).uuid),this.transmission!==void 0&&(n.transmission=this.transmission),this.transmissionMap&&this.transmissionMap.isTexture&&(n.transmissionMap=this.transmissionMap.toJSON(e).uuid),this.thickness!==void 0&&(n.thickness=this.thickness),this.thicknessMap&&this.thicknessMap.isTexture&&(n.thicknessMap=this.thicknessMap.toJSON(e).uuid),this.attenuationDistance!==void 0&&(n.attenuationDistance=this.attenuationDistance),this.attenuationColor!==void 0&&(n.attenuationColor=this.attenuationColor.getHex()),this.size!==void 0&&(n.size=this.size),this.sizeAttenuation!==void 0&&(n.sizeAttenuation=this.sizeAttenuation),Array.isArray(this.clippingPlanes)&&this.clippingPlanes.length>0&&(n.clippingPlanes=this.clippingPlanes.map(s=>s.toJSON())),this.rotation!==void 0&&(n.rotation=this.rotation),this.depthPacking!==void 0&&(n.depthPacking=this.depthPacking),this.linewidth!==void 0&&(n.linewidth=this.linewidth),this.linecap!==void 0&&(n.linecap=this.linecap),this.linejoin!==void 0&&(n.linejoin=this.linejoin),this.dashSize!==void 0&&(n.dashSize=this.dashSize),this.gapSize!==void 0&&(n.gapSize=this.gapSize),this.scale!==void 0&&(n.scale=this.scale),this.wireframe!==void 0&&(n.wireframe=this.wireframe),this.wireframeLinewidth!==void 0&&(n.wireframeLinewidth=this.wireframeLinewidth),this.wireframeLinecap!==void 0&&(n.wireframeLinecap=this.wireframeLinecap),this.wireframeLinejoin!==void 0&&(n.wireframeLinejoin=this.wireframeLinejoin),this.flatShading!==void 0&&(n.flatShading=this.flatShading),this.fog!==void 0&&(n.fog=this.fog),Object.keys(this.userData).length>0&&(n.userData=this.userData);function r(s){const o=[];for(const a in s){const c=s[a];delete c.metadata,o.push(c)}return o}if(t){const s=r(e.textures),o=r(e.images);s.length>0&&(n.textures=s),o.length>0&&(n.images=o)}return n}fromJSON(e,t){if(e.uuid!==void 0&&(this.uuid=e.uuid),e.name!==void 0&&(this.name=e.name),e.color!==void 0&&this.color!==void 0&&this.color.setHex(e.color),e.roughness!==void 0&&(this.roughness=e.roughness),e.metalness!==void 0&&(this.metalness=e.metalness),e.sheen!==void 0&&(this.sheen=e.sheen),e.sheenColor!==void 0&&(this.sheenColor=new ft().setHex(e.sheenColor)),e.sheenRoughness!==void 0&&(this.sheenRoughness=e.sheenRoughness),e.emissive!==void 0&&this.emissive!==void 0&&this.emissive.setHex(e.emissive),e.specular!==void 0&&this.specular!==void 0&&this.specular.setHex(e.specular),e.specularIntensity!==void 0&&(this.specularIntensity=e.specularIntensity),e.specularColor!==void 0&&this.specularColor!==void 0&&this.specularColor.setHex(e.specularColor),e.shininess!==void 0&&(this.shininess=e.shininess),e.clearcoat!==void 0&&(this.clearcoat=e.clearcoat),e.clearcoatRoughness!==void 0&&(this.clearcoatRoughness=e.clearcoatRoughness),e.diffuseRoughness!==void 0&&(this.diffuseRoughness=e.diffuseRoughness),e.dispersion!==void 0&&(this.dispersion=e.dispersion),e.retroreflectivity!==void 0&&(this.retroreflectivity=e.retroreflectivity),e.iridescence!==void 0&&(this.iridescence=e.iridescence),e.iridescenceIOR!==void 0&&(this.iridescenceIOR=e.iridescenceIOR),e.iridescenceThicknessMinimum!==void 0&&(this.iridescenceThicknessMinimum=e.iridescenceThicknessMinimum),e.iridescenceThicknessMaximum!==void 0&&(this.iridescenceThicknessMaximum=e.iridescenceThicknessMaximum),e.iridescenceThicknessRange!==void 0&&(this.iridescenceThicknessMinimum=e.iridescenceThicknessRange[0],this.iridescenceThicknessMaximum=e.iridescenceThicknessRange[1]),e.transmission!==void 0&&(this.transmission=e.transmission),e.thickness!==void 0&&(this.thickness=e.thickness),e.attenuationDistance!==void 0&&(this.attenuationDistance=e.attenuationDistance),e.attenuationColor!==void 0&&this.attenuationColor!==void 0&&this.attenuationColor.setHex(e.attenuationColor),e.anisotropy!==void 0&&(this.anisotropy=e.anisotropy),e.anisotropyRotation!==void 0&&(this.anisotropyRotation=e.anisotropyRotation),e.fog!==void 0&&(this.fog=e.fog),e.flatShading!==void 0&&(this.flatShading=e.flatShading),e.blending!==void 0&&(this.blending=e.blending),e.combine!==void 0&&(this.combine=e.combine),e.side!==void 0&&(this.side=e.side),e.shadowSide!==void 0&&(this.shadowSide=e.shadowSide),e.opacity!==void 0&&(this.opacity=e.opacity),e.transparent!==void 0&&(this.transparent=e.transparent),e.alphaTest!==void 0&&(this.alphaTest=e.alphaTest),e.alphaHash!==void 0&&(this.alphaHash=e.alphaHash),e.depthFunc!==void 0&&(this.depthFunc=e.depthFunc),e.depthTest!==void 0&&(this.depthTest=e.depthTest),e.depthWrite!==void 0&&(this.depthWrite=e.depthWrite),e.colorWrite!==void 0&&(this.colorWrite=e.colorWrite),e.clippingPlanes!==void 0&&(this.clippingPlanes=e.clippingPlanes.map(n=>new br().fromJSON(n))),e.clipIntersection!==void 0&&(this.clipIntersection=e.clipIntersection),e.clipShadows!==void 0&&(this.clipShadows=e.clipShadows),e.depthPacking!==void 0&&(this.depthPacking=e.depthPacking),e.blendSrc!==void 0&&(this.blendSrc=e.blendSrc),e.blendDst!==void 0&&(this.blendDst=e.blendDst),e.blendEquation!==void 0&&(this.blendEquation=e.blendEquation),e.blendSrcAlpha!==void 0&&(this.blendSrcAlpha=e.blendSrcAlpha),e.blendDstAlpha!==void 0&&(this.blendDstAlpha=e.blendDstAlpha),e.blendEquationAlpha!==void 0&&(this.blendEquationAlpha=e.blendEquationAlpha),e.blendColor!==void 0&&this.blendColor!==void 0&&this.blendColor.setHex(e.blendColor),e.blendAlpha!==void 0&&(this.blendAlpha=e.blendAlpha),e.stencilWriteMask!==void 0&&(this.stencilWriteMask=e.stencilWriteMask),e.stencilFunc!==void 0&&(this.stencilFunc=e.stencilFunc),e.stencilRef!==void 0&&(this.stencilRef=e.stencilRef),e.stencilFuncMask!==void 0&&(this.stencilFuncMask=e.stencilFuncMask),e.stencilFail!==void 0&&(this.stencilFail=e.stencilFail),e.stencilZFail!==void 0&&(this.stencilZFail=e.stencilZFail),e.stencilZPass!==void 0&&(this.stencilZPass=e.stencilZPass),e.stencilWrite!==void 0&&(this.stencilWrite=e.stencilWrite),e.wireframe!==void 0&&(this.wireframe=e.wireframe),e.wireframeLinewidth!==void 0&&(this.wireframeLinewidth=e.wireframeLinewidth),e.wireframeLinecap!==void 0&&(this.wireframeLinecap=e.wireframeLinecap),e.wireframeLinejoin!==void 0&&(this.wireframeLinejoin=e.wireframeLinejoin),e.rotation!==void 0&&(this.rotation=e.rotation),e.linewidth!==void 0&&(this.linewidth=e.linewidth),e.linecap!==void 0&&(this.linecap=e.linecap),e.linejoin!==void 0&&(this.linejoin=e.linejoin),e.dashSize!==void 0&&(this.dashSize=e.dashSize),e.gapSize!==void 0&&(this.gapSize=e.gapSize),e.scale!==void 0&&(this.scale=e.scale),e.polygonOffset!==void 0&&(this.polygonOffset=e.polygonOffset),e.polygonOffsetFactor!==void 0&&(this.polygonOffsetFactor=e.polygonOffsetFactor),e.polygonOffsetUnits!==void 0&&(this.polygonOffsetUnits=e.polygonOffsetUnits),e.dithering!==void 0&&(this.dithering=e.dithering),e.alphaToCoverage!==void 0&&(this.alphaToCoverage=e.alphaToCoverage),e.premultipliedAlpha!==void 0&&(this.premultipliedAlpha=e.premultipliedAlpha),e.forceSinglePass!==void 0&&(this.forceSinglePass=e.forceSinglePass),e.allowOverride!==void 0&&(this.allowOverride=e.allowOverride),e.visible!==void 0&&(this.visible=e.visible),e.toneMapped!==void 0&&(this.toneMapped=e.toneMapped),e.userData!==void 0&&(this.userData=e.userData),e.vertexColors!==void 0&&(typeof e.vertexColors=="number"?this.vertexColors=e.vertexColors>0:this.vertexColors=e.vertexColors),e.size!==void 0&&(this.size=e.size),e.sizeAttenuation!==void 0&&(this.sizeAttenuation=e.sizeAttenuation),e.map!==void 0&&(this.map=t[e.map]||null),e.matcap!==void 0&&(this.matcap=t[e.matcap]||null),e.alphaMap!==void 0&&(this.alphaMap=t[e.alphaMap]||null),e.bumpMap!==void 0&&(this.bumpMap=t[e.bumpMap]||null),e.bumpScale!==void 0&&(this.bumpScale=e.bumpScale),e.normalMap!==void 0&&(this.normalMap=t[e.normalMap]||null),e.normalMapType!==void 0&&(this.normalMapType=e.normalMapType),e.normalScale!==void 0){let n=e.normalScale;Array.isArray(n)===!1&&(n=[n,n]),this.normalScale=new Ue().fromArray(n)}return e.displacementMap!==void 0&&(this.displacementMap=t[e.displacementMap]||null),e.displacementScale!==void 0&&(this.displacementScale=e.displacementScale),e.displacementBias!==void 0&&(this.displacementBias=e.displacementBias),e.roughnessMap!==void 0&&(this.roughnessMap=t[e.roughnessMap]||null),e.metalnessMap!==void 0&&(this.metalnessMap=t[e.metalnessMap]||null),e.emissiveMap!==void 0&&(this.emissiveMap=t[e.emissiveMap]||null),e.emissiveIntensity!==void 0&&(this.emissiveIntensity=e.emissiveIntensity),e.specularMap!==void 0&&(this.specularMap=t[e.specularMap]||null),e.specularIntensityMap!==void 0&&(this.specularIntensityMap=t[e.specularIntensityMap]||null),e.specularColorMap!==void 0&&(this.specularColorMap=t[e.specularColorMap]||null),e.envMap!==void 0&&(this.envMap=t[e.envMap]||null),e.envMapRotation!==void 0&&this.envMapRotation.fromArray(e.envMapRotation),e.envMapIntensity!==void 0&&(this.envMapIntensity=e.envMapIntensity),e.reflectivity!==void 0&&(this.reflectivity=e.reflectivity),e.refractionRatio!==void 0&&(this.refractionRatio=e.refractionRatio),e.lightMap!==void 0&&(this.lightMap=t[e.lightMap]||null),e.lightMapIntensity!==void 0&&(this.lightMapIntensity=e.lightMapIntensity),e.aoMap!==void 0&&(this.aoMap=t[e.aoMap]||null),e.aoMapIntensity!==void 0&&(this.aoMapIntensity=e.aoMapIntensity),e.gradientMap!==void 0&&(this.gradientMap=t[e.gradientMap]||null),e.clearcoatMap!==void 0&&(this.clearcoatMap=t[e.clearcoatMap]||null),e.clearcoatRoughnessMap!==void 0&&(this.clearcoatRoughnessMap=t[e.clearcoatRoughnessMap]||null),e.clearcoatNormalMap!==void 0&&(this.clearcoatNormalMap=t[e.clearcoatNormalMap]||null),e.clearcoatNormalScale!==void 0&&(this.clearcoatNormalScale=new Ue().fromArray(e.clearcoatNormalScale)),e.diffuseRoughnessMap!==void 0&&(this.diffuseRoughnessMap=t[e.diffuseRoughnessMap]||null),e.iridescenceMap!==void 0&&(this.iridescenceMap=t[e.iridescenceMap]||null),e.iridescenceThicknessMap!==void 0&&(this.iridescenceThicknessMap=t[e.iridescenceThicknessMap]||null),e.transmissionMap!==void 0&&(this.transmissionMap=t[e.transmissionMap]||null),e.thicknessMap!==void 0&&(this.thicknessMap=t[e.thicknessMap]||null),e.anisotropyMap!==void 0&&(this.anisotropyMap=t[e.anisotropyMap]||null),e.sheenColorMap!==void 0&&(this.sheenColorMap=t[e.sheenColorMap]||null),e.sheenRoughnessMap!==void 0&&(this.sheenRoughnessMap=t[e.sheenRoughnessMap]||null),this}clone(){return new this.constructor().copy(this)}copy(e){this.name=e.name,this.blending=e.blending,this.side=e.side,this.vertexColors=e.vertexColors,this.opacity=e.opacity,this.transparent=e.transparent,this.blendSrc=e.blendSrc,this.blendDst=e.blendDst,this.blendEquation=e.blendEquation,this.blendSrcAlpha=e.blendSrcAlpha,this.blendDstAlpha=e.blendDstAlpha,this.blendEquationAlpha=e.blendEquationAlpha,this.blendColor.copy(e.blendColor),this.blendAlpha=e.blendAlpha,this.depthFunc=e.depthFunc,this.depthTest=e.depthTest,this.depthWrite=e.depthWrite,this.stencilWriteMask=e.stencilWriteMask,this.stencilFunc=e.stencilFunc,this.stencilRef=e.stencilRef,this.stencilFuncMask=e.stencilFuncMask,this.stencilFail=e.stencilFail,this.stencilZFail=e.stencilZFail,this.stencilZPass=e.stencilZPass,this.stencilWrite=e.stencilWrite;const t=e.clippingPlanes;let n=null;if(t!==null){const r=t.length;n=new Array(r);for(let s=0;s!==r;++s)n[s]=t[s].clone()}return this.clippingPlanes=n,this.clipIntersection=e.clipIntersection,this.clipShadows=e.clipShadows,this.shadowSide=e.shadowSide,this.colorWrite=e.colorWrite,this.precision=e.precision,this.polygonOffset=e.polygonOffset,this.polygonOffsetFactor=e.polygonOffsetFactor,this.polygonOffsetUnits=e.polygonOffsetUnits,this.dithering=e.dithering,this.alphaTest=e.alphaTest,this.alphaHash=e.alphaHash,this.alphaToCoverage=e.alphaToCoverage,this.premultipliedAlpha=e.premultipliedAlpha,this.forceSinglePass=e.forceSinglePass,this.allowOverride=e.allowOverride,this.visible=e.visible,this.toneMapped=e.toneMapped,this.userData=JSON.parse(JSON.stringify(e.userData)),this}dispose(){this.dispatchEvent({type:"dispose"})}set needsUpdate(e){e===!0&&this.version++}}const Mr=new H,Qu=new H,al=new H,ll=new H;class Oa{constructor(e=new H,t=new H(0,0,-1)){this.origin=e,this.direction=t}set(e,t){return this.origin.copy(e),this.direction.copy(t),this}copy(e){return this.origin.copy(e.origin),this.direction.copy(e.direction),this}at(e,t){return t.copy(this.origin).addScaledVector(this.direction,e)}lookAt(e){return this.direction.copy(e).sub(this.origin).normalize(),this}recast(e){return this.origin.copy(this.at(e,Mr)),this}closestPointToPoint(e,t){t.subVectors(e,this.origin);const n=t.dot(this.direction);return n<0?t.copy(this.origin):t.copy(this.origin).addScaledVector(this.direction,n)}distanceToPoint(e){return Math.sqrt(this.distanceSqToPoint(e))}distanceSqToPoint(e){const t=Mr.subVectors(e,this.origin).dot(this.direction);return t<0?this.origin.distanceToSquared(e):(Mr.copy(this.origin).addScaledVector(this.direction,t),Mr.distanceToSquared(e))}distanceSqToSegment(e,t,n,r){Qu.copy(e).add(t).multiplyScalar(.5),al.copy(t).sub(e).normalize(),ll.copy(this.origin).sub(Qu);const s=e.distanceTo(t)*.5,o=-this.direction.dot(al),a=ll.dot(this.direction),c=-ll.dot(al),l=ll.lengthSq(),h=Math.abs(1-o*o);let d,f,p,m;if(h>0)if(d=o*c-a,f=o*a-c,m=s*h,d>=0)if(f>=-m)if(f<=m){const E=1/h;d*=E,f*=E,p=d*(d+o*f+2*a)+f*(o*d+f+2*c)+l}else f=s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;else f=-s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;else f<=-m?(d=Math.max(0,-(-o*s+a)),f=d>0?-s:Math.min(Math.max(-s,-c),s),p=-d*d+f*(f+2*c)+l):f<=m?(d=0,f=Math.min(Math.max(-s,-c),s),p=f*(f+2*c)+l):(d=Math.max(0,-(o*s+a)),f=d>0?s:Math.min(Math.max(-s,-c),s),p=-d*d+f*(f+2*c)+l);else f=o>0?-s:s,d=Math.max(0,-(o*f+a)),p=-d*d+f*(f+2*c)+l;return n&&n.copy(this.origin).addScaledVector(this.direction,d),r&&r.copy(Qu).addScaledVector(al,f),p}intersectSphere(e,t){if(e.radius<0)return null;Mr.subVectors(e.center,this.origin);const n=Mr.dot(this.direction),r=Mr.dot(Mr)-n*n,s=e.radius*e.radius;if(r>s)return null;const o=Math.sqrt(s-r),a=n-o,c=n+o;return c<0?null:a<0?this.at(c,t):this.at(a,t)}intersectsSphere(e){return e.radius<0?!1:this.distanceSqToPoint(e.center)<=e.radius*e.radius}distanceToPlane(e){const t=e.normal.dot(this.direction);if(t===0)return e.distanceToPoint(this.origin)===0?0:null;const n=-(this.origin.dot(e.normal)+e.constant)/t;return n>=0?n:null}intersectPlane(e,t){const n=this.distanceToPlane(e);return n===null?null:this.at(n,t)}intersectsPlane(e){const t=e.distanceToPoint(this.origin);return t===0||e.normal.dot(this.direction)*t<0}intersectBox(e,t){let n,r,s,o,a,c;const l=1/this.direction.x,h=1/this.direction.y,d=1/this.direction.z,f=this.origin;return l>=0?(n=(e.min.x-f.x)*l,r=(e.max.x-f.x)*l):(n=(e.max.x-f.x)*l,r=(e.min.x-f.x)*l),h>=0?(s=(e.min.y-f.y)*h,o=(e.max.y-f.y)*h):(s=(e.max.y-f.y)*h,o=(e.min.y-f.y)*h),n>o||s>r||((s>n||isNaN(n))&&(n=s),(o<r||isNaN(r))&&(r=o),d>=0?(a=(e.min.z-f.z)*d,c=(e.max.z-f.z)*d):(a=(e.max.z-f.z)*d,c=(e.min.z-f.z)*d),n>c||a>r)||((a>n||n!==n)&&(n=a),(c<r||r!==r)&&(r=c),r<0)?null:this.at(n>=0?n:r,t)}intersectsBox(e){return this.intersectBox(e,Mr)!==null}intersectTriangle(e,t,n,r,s){const o=this.origin,a=this.direction,c=a.x,l=a.y,h=a.z,d=e.x-o.x,f=e.y-o.y,p=e.z-o.z,m=t.x-o.x,E=t.y-o.y,g=t.z-o.z,_=n.x-o.x,M=n.y-o.y,S=n.z-o.z,b=Math.abs(c),C=Math.abs(l),R=Math.abs(h);let v,A,B,D,O,W,j,F,Y,ie,$,re;if(b>=C&&b>=R?(B=c,W=d,Y=m,re=_,c>=0?(v=l,A=h,D=f,O=p,j=E,F=g,ie=M,$=S):(v=h,A=l,D=p,O=f,j=g,F=E,ie=S,$=M)):C>=R?(B=l,W=f,Y=E,re=M,l>=0?(v=h,A=c,D=p,O=d,j=g,F=m,ie=S,$=_):(v=c,A=h,D=d,O=p,j=m,F=g,ie=_,$=S)):(B=h,W=p,Y=g,re=S,h>=0?(v=c,A=l,D=d,O=f,j=m,F=E,ie=_,$=M):(v=l,A=c,D=f,O=d,j=E,F=m,ie=M,$=_)),B===0)return null;const ne=v/B,K=A/B,se=1/B,de=D-ne*W,he=O-K*W,ae=j-ne*Y,_e=F-K*Y,xe=ie-ne*re,me=$-K*re,Me=xe*_e-me*ae,ze=de*me-he*xe,tt=ae*he-_e*de;if(r){if(Me<0||ze<0||tt<0)return null}else if((Me<0||ze<0||tt<0)&&(Me>0||ze>0||tt>0))return null;const ke=Me+ze+tt;if(ke===0)return null;const rt=se*(Me*W+ze*Y+tt*re);return(ke>0?rt<0:rt>0)?null:this.at(rt/ke,s)}applyMatrix4(e){return this.origin.applyMatrix4(e),this.direction.transformDirection(e),this}equals(e){return e.origin.equals(this.origin)&&e.direction.equals(this.direction)}clone(){return new this.constructor().copy(this)}}class Fa extends Cs{constructor(e){super(),this.isMeshBasicMaterial=!0,this.type="MeshBasicMaterial",this.color=new ft(16777215),this.map=null,this.lightMap=null,this.lightMapIntensity=1,this.aoMap=null,this.aoMapIntensity=1,this.specularMap=null,this.alphaMap=null,this.envMap=null,this.envMapRotation=new Pr,this.combine=Qf,this.reflectivity=1,this.refractionRatio=.98,this.wireframe=!1,this.wireframeLinewidth=1,this.wireframeLinecap="round",this.wireframeLinejoin="round",this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.lightMap=e.lightMap,this.lightMapIntensity=e.lightMapIntensity,this.aoMap=e.aoMap,this.aoMapIntensity=e.aoMapIntensity,this.specularMap=e.specularMap,this.alphaMap=e.alphaMap,this.envMap=e.envMap,this.envMapRotation.copy(e.envMapRotation),this.combine=e.combine,this.reflectivity=e.reflectivity,this.refractionRatio=e.refractionRatio,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.wireframeLinecap=e.wireframeLinecap,this.wireframeLinejoin=e.wireframeLinejoin,this.fog=e.fog,this}}const Im=new St,us=new Oa,cl=new Dr,Nm=new H,ul=new H,hl=new H,fl=new H,eh=new H,dl=new H,Um=new H,pl=new H;class Ne extends on{constructor(e=new Xt,t=new Fa){super(),this.isMesh=!0,this.type="Mesh",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.count=1,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}getVertexPosition(e,t){const n=this.geometry,r=n.attributes.position,s=n.morphAttributes.position,o=n.morphTargetsRelative;t.fromBufferAttribute(r,e);const a=this.morphTargetInfluences;if(s&&a){dl.set(0,0,0);for(let c=0,l=s.length;c<l;c++){const h=a[c],d=s[c];h!==0&&(eh.fromBufferAttribute(d,e),o?dl.addScaledVector(eh,h):dl.addScaledVector(eh.sub(t),h))}t.add(dl)}return t}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.material,s=this.matrixWorld;r!==void 0&&(n.boundingSphere===null&&n.computeBoundingSphere(),cl.copy(n.boundingSphere),cl.applyMatrix4(s),us.copy(e.ray).recast(e.near),!(cl.containsPoint(us.origin)===!1&&(us.intersectSphere(cl,Nm)===null||us.origin.distanceToSquared(Nm)>(e.far-e.near)**2))&&(Im.copy(s).invert(),us.copy(e.ray).applyMatrix4(Im),!(n.boundingBox!==null&&us.intersectsBox(n.boundingBox)===!1)&&this._computeIntersections(e,t,us)))}_computeIntersections(e,t,n){let r;const s=this.geometry,o=this.material,a=s.index,c=s.attributes.position,l=s.attributes.uv,h=s.attributes.uv1,d=s.attributes.normal,f=s.groups,p=s.drawRange;if(a!==null)if(Array.isArray(o))for(let m=0,E=f.length;m<E;m++){const g=f[m],_=o[g.materialIndex],M=Math.max(g.start,p.start),S=Math.min(a.count,Math.min(g.start+g.count,p.start+p.count));for(let b=M,C=S;b<C;b+=3){const R=a.getX(b),v=a.getX(b+1),A=a.getX(b+2);r=ml(this,_,e,n,l,h,d,R,v,A),r&&(r.faceIndex=Math.floor(b/3),r.face.materialIndex=g.materialIndex,t.push(r))}}else{const m=Math.max(0,p.start),E=Math.min(a.count,p.start+p.count);for(let g=m,_=E;g<_;g+=3){const M=a.getX(g),S=a.getX(g+1),b=a.getX(g+2);r=ml(this,o,e,n,l,h,d,M,S,b),r&&(r.faceIndex=Math.floor(g/3),t.push(r))}}else if(c!==void 0)if(Array.isArray(o))for(let m=0,E=f.length;m<E;m++){const g=f[m],_=o[g.materialIndex],M=Math.max(g.start,p.start),S=Math.min(c.count,Math.min(g.start+g.count,p.start+p.count));for(let b=M,C=S;b<C;b+=3){const R=b,v=b+1,A=b+2;r=ml(this,_,e,n,l,h,d,R,v,A),r&&(r.faceIndex=Math.floor(b/3),r.face.materialIndex=g.materialIndex,t.push(r))}}else{const m=Math.max(0,p.start),E=Math.min(c.count,p.start+p.count);for(let g=m,_=E;g<_;g+=3){const M=g,S=g+1,b=g+2;r=ml(this,o,e,n,l,h,d,M,S,b),r&&(r.faceIndex=Math.floor(g/3),t.push(r))}}}}function $M(i,e,t,n,r,s,o,a){let c;if(e.side===ui?c=n.intersectTriangle(o,s,r,!0,a):c=n.intersectTriangle(r,s,o,e.side===Es,a),c===null)return null;pl.copy(a),pl.applyMatrix4(i.matrixWorld);const l=t.ray.origin.distanceTo(pl);return l<t.near||l>t.far?null:{distance:l,point:pl.clone(),object:i}}function ml(i,e,t,n,r,s,o,a,c,l){i.getVertexPosition(a,ul),i.getVertexPosition(c,hl),i.getVertexPosition(l,fl);const h=$M(i,e,t,n,ul,hl,fl,Um);if(h){const d=new H;Pi.getBarycoord(Um,ul,hl,fl,d),r&&(h.uv=Pi.getInterpolatedAttribute(r,a,c,l,d,new Ue)),s&&(h.uv1=Pi.getInterpolatedAttribute(s,a,c,l,d,new Ue)),o&&(h.normal=Pi.getInterpolatedAttribute(o,a,c,l,d,new H),h.normal.dot(n.direction)>0&&h.normal.multiplyScalar(-1));const f={a,b:c,c:l,normal:new H,materialIndex:0};Pi.getNormal(ul,hl,fl,f.normal),h.face=f,h.barycoord=d}return h}class Y_ extends ii{constructor(e=null,t=1,n=1,r,s,o,a,c,l=Vn,h=Vn,d,f){super(null,o,a,c,l,h,r,s,d,f),this.isDataTexture=!0,this.image={data:e,width:t,height:n},this.generateMipmaps=!1,this.flipY=!1,this.unpackAlignment=1}}class Om extends Di{constructor(e,t,n,r=1){super(e,t,n),this.isInstancedBufferAttribute=!0,this.meshPerAttribute=r}copy(e){return super.copy(e),this.meshPerAttribute=e.meshPerAttribute,this}toJSON(){const e=super.toJSON();return e.meshPerAttribute=this.meshPerAttribute,e.isInstancedBufferAttribute=!0,e}}const Qs=new St,Fm=new St,gl=[],km=new hr,ZM=new St,$o=new Ne,Zo=new Dr;class Bm extends Ne{constructor(e,t,n){super(e,t),this.isInstancedMesh=!0,this.instanceMatrix=new Om(new Float32Array(n*16),16),this.instanceColor=null,this.morphTexture=null,this.count=n,this.boundingBox=null,this.boundingSphere=null;for(let r=0;r<n;r++)this.setMatrixAt(r,ZM)}computeBoundingBox(){const e=this.geometry,t=this.count;this.boundingBox===null&&(this.boundingBox=new hr),e.boundingBox===null&&e.computeBoundingBox(),this.boundingBox.makeEmpty();for(let n=0;n<t;n++)this.getMatrixAt(n,Qs),km.copy(e.boundingBox).applyMatrix4(Qs),this.boundingBox.union(km)}computeBoundingSphere(){const e=this.geometry,t=this.count;this.boundingSphere===null&&(this.boundingSphere=new Dr),e.boundingSphere===null&&e.computeBoundingSphere(),this.boundingSphere.makeEmpty();for(let n=0;n<t;n++)this.getMatrixAt(n,Qs),Zo.copy(e.boundingSphere).applyMatrix4(Qs),this.boundingSphere.union(Zo)}copy(e,t){return super.copy(e,t),this.instanceMatrix.copy(e.instanceMatrix),this.morphTexture=e.morphTexture!==null?e.morphTexture.clone():null,this.instanceColor=e.instanceColor!==null?e.instanceColor.clone():null,this.count=e.count,this.boundingBox=e.boundingBox!==null?e.boundingBox.clone():null,this.boundingSphere=e.boundingSphere!==null?e.boundingSphere.clone():null,this}getColorAt(e,t){return this.instanceColor===null?t.setRGB(1,1,1):t.fromArray(this.instanceColor.array,e*3)}getMatrixAt(e,t){return t.fromArray(this.instanceMatrix.array,e*16)}getMorphAt(e,t){const n=t.morphTargetInfluences,r=this.morphTexture.source.data.data,s=n.length+1,o=e*s+1;for(let a=0;a<n.length;a++)n[a]=r[o+a]}raycast(e,t){const n=this.matrixWorld,r=this.count;if($o.geometry=this.geometry,$o.material=this.material,$o.material!==void 0&&(this.boundingSphere===null&&this.computeBoundingSphere(),Zo.copy(this.boundingSphere),Zo.applyMatrix4(n),e.ray.intersectsSphere(Zo)!==!1))for(let s=0;s<r;s++){this.getMatrixAt(s,Qs),Fm.multiplyMatrices(n,Qs),$o.matrixWorld=Fm,$o.raycast(e,gl);for(let o=0,a=gl.length;o<a;o++){const c=gl[o];c.instanceId=s,c.object=this,t.push(c)}gl.length=0}}setColorAt(e,t){return this.instanceColor===null&&(this.instanceColor=new Om(new Float32Array(this.instanceMatrix.count*3).fill(1),3)),t.toArray(this.instanceColor.array,e*3),this}setMatrixAt(e,t){return t.toArray(this.instanceMatrix.array,e*16),this}setMorphAt(e,t){const n=t.morphTargetInfluences,r=n.length+1;this.morphTexture===null&&(this.morphTexture=new Y_(new Float32Array(r*this.count),r,this.count,id,Vi));const s=this.morphTexture.source.data.data;let o=0;for(let l=0;l<n.length;l++)o+=n[l];const a=this.geometry.morphTargetsRelative?1:1-o,c=r*e;return s[c]=a,s.set(n,c+1),this}updateMorphTargets(){}dispose(){super.dispose(),this.instanceMatrix.dispose(),this.instanceColor!==null&&this.instanceColor.dispose(),this.morphTexture!==null&&(this.morphTexture.dispose(),this.morphTexture=null)}}const hs=new Dr,KM=new Ue(.5,.5),_l=new H;class Ca{constructor(e=new br,t=new br,n=new br,r=new br,s=new br,o=new br){this.planes=[e,t,n,r,s,o]}set(e,t,n,r,s,o){const a=this.planes;return a[0].copy(e),a[1].copy(t),a[2].copy(n),a[3].copy(r),a[4].copy(s),a[5].copy(o),this}copy(e){const t=this.planes;for(let n=0;n<6;n++)t[n].copy(e.planes[n]);return this}setFromProjectionMatrix(e,t=Wi,n=!1){const r=this.planes,s=e.elements,o=s[0],a=s[1],c=s[2],l=s[3],h=s[4],d=s[5],f=s[6],p=s[7],m=s[8],E=s[9],g=s[10],_=s[11],M=s[12],S=s[13],b=s[14],C=s[15];if(r[0].setComponents(l-o,p-h,_-m,C-M).normalize(),r[1].setComponents(l+o,p+h,_+m,C+M).normalize(),r[2].setComponents(l+a,p+d,_+E,C+S).normalize(),r[3].setComponents(l-a,p-d,_-E,C-S).normalize(),n)r[4].setComponents(c,f,g,b).normalize(),r[5].setComponents(l-c,p-f,_-g,C-b).normalize();else if(r[4].setComponents(l-c,p-f,_-g,C-b).normalize(),t===Wi)r[5].setComponents(l+c,p+f,_+g,C+b).normalize();else if(t===Ta)r[5].setComponents(c,f,g,b).normalize();else throw new Error("THREE.Frustum.setFromProjectionMatrix(): Invalid coordinate system: "+t);return this}intersectsObject(e){if(e.boundingSphere!==void 0)e.boundingSphere===null&&e.computeBoundingSphere(),hs.copy(e.boundingSphere).applyMatrix4(e.matrixWorld);else{const t=e.geometry;t.boundingSphere===null&&t.computeBoundingSphere(),hs.copy(t.boundingSphere).applyMatrix4(e.matrixWorld)}return this.intersectsSphere(hs)}intersectsSprite(e){hs.center.set(0,0,0);const t=KM.distanceTo(e.center);return hs.radius=.7071067811865476+t,hs.applyMatrix4(e.matrixWorld),this.intersectsSphere(hs)}intersectsSphere(e){const t=this.planes,n=e.center,r=-e.radius;for(let s=0;s<6;s++)if(t[s].distanceToPoint(n)<r)return!1;return!0}intersectsBox(e){const t=this.planes;for(let n=0;n<6;n++){const r=t[n];if(_l.x=r.normal.x>0?e.max.x:e.min.x,_l.y=r.normal.y>0?e.max.y:e.min.y,_l.z=r.normal.z>0?e.max.z:e.min.z,r.distanceToPoint(_l)<0)return!1}return!0}containsPoint(e){const t=this.planes;for(let n=0;n<6;n++)if(t[n].distanceToPoint(e)<0)return!1;return!0}clone(){return new this.constructor().copy(this)}}const zm=new St;class fd{constructor(){this.coordinateSystem=Wi,this._frustums=[],this._count=0}setFromArrayCamera(e){const t=e.cameras,n=this._frustums;for(let r=0;r<t.length;r++){const s=t[r];zm.multiplyMatrices(s.projectionMatrix,s.matrixWorldInverse),n[r]===void 0&&(n[r]=new Ca),n[r].setFromProjectionMatrix(zm,s.coordinateSystem,s.reversedDepth)}return this._count=t.length,this}getFrustum(e){return this._frustums[e]}intersectsObject(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsObject(e))return!0;return!1}intersectsSprite(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsSprite(e))return!0;return!1}intersectsSphere(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsSphere(e))return!0;return!1}intersectsBox(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].intersectsBox(e))return!0;return!1}containsPoint(e){const t=this._frustums;for(let n=0;n<this._count;n++)if(t[n].containsPoint(e))return!0;return!1}copy(e){this.coordinateSystem=e.coordinateSystem;const t=this._frustums,n=e._frustums;for(let r=0;r<e._count;r++)t[r]===void 0&&(t[r]=new Ca),t[r].copy(n[r]);return this._count=e._count,this}clone(){return new fd().copy(this)}}class rr extends Cs{constructor(e){super(),this.isLineBasicMaterial=!0,this.type="LineBasicMaterial",this.color=new ft(16777215),this.map=null,this.linewidth=1,this.linecap="round",this.linejoin="round",this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.linewidth=e.linewidth,this.linecap=e.linecap,this.linejoin=e.linejoin,this.fog=e.fog,this}}const vc=new H,xc=new H,Hm=new St,Ko=new Oa,vl=new Dr,th=new H,Gm=new H;class Ai extends on{constructor(e=new Xt,t=new rr){super(),this.isLine=!0,this.type="Line",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}computeLineDistances(){const e=this.geometry;if(e.index===null){const t=e.attributes.position,n=[0];for(let r=1,s=t.count;r<s;r++)vc.fromBufferAttribute(t,r-1),xc.fromBufferAttribute(t,r),n[r]=n[r-1],n[r]+=vc.distanceTo(xc);e.setAttribute("lineDistance",new gt(n,1))}else Qe("Line.computeLineDistances(): Computation only possible with non-indexed BufferGeometry.");return this}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.matrixWorld,s=e.params.Line.threshold,o=n.drawRange;if(n.boundingSphere===null&&n.computeBoundingSphere(),vl.copy(n.boundingSphere),vl.applyMatrix4(r),vl.radius+=s,e.ray.intersectsSphere(vl)===!1)return;Hm.copy(r).invert(),Ko.copy(e.ray).applyMatrix4(Hm);const a=s/((this.scale.x+this.scale.y+this.scale.z)/3),c=a*a,l=this.isLineSegments?2:1,h=n.index,f=n.attributes.position;if(h!==null){const p=Math.max(0,o.start),m=Math.min(h.count,o.start+o.count);for(let E=p,g=m-1;E<g;E+=l){const _=h.getX(E),M=h.getX(E+1),S=xl(this,e,Ko,c,_,M,E);S&&t.push(S)}if(this.isLineLoop){const E=h.getX(m-1),g=h.getX(p),_=xl(this,e,Ko,c,E,g,m-1);_&&t.push(_)}}else{const p=Math.max(0,o.start),m=Math.min(f.count,o.start+o.count);for(let E=p,g=m-1;E<g;E+=l){const _=xl(this,e,Ko,c,E,E+1,E);_&&t.push(_)}if(this.isLineLoop){const E=xl(this,e,Ko,c,m-1,p,m-1);E&&t.push(E)}}}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}}function xl(i,e,t,n,r,s,o){const a=i.geometry.attributes.position;if(vc.fromBufferAttribute(a,r),xc.fromBufferAttribute(a,s),t.distanceSqToSegment(vc,xc,th,Gm)>n)return;th.applyMatrix4(i.matrixWorld);const l=e.ray.origin.distanceTo(th);if(!(l<e.near||l>e.far))return{distance:l,point:Gm.clone().applyMatrix4(i.matrixWorld),index:o,face:null,faceIndex:null,barycoord:null,object:i}}const Vm=new H,Wm=new H;class _a extends Ai{constructor(e,t){super(e,t),this.isLineSegments=!0,this.type="LineSegments"}computeLineDistances(){const e=this.geometry;if(e.index===null){const t=e.attributes.position,n=[];for(let r=0,s=t.count;r<s;r+=2)Vm.fromBufferAttribute(t,r),Wm.fromBufferAttribute(t,r+1),n[r]=r===0?0:n[r-1],n[r+1]=n[r]+Vm.distanceTo(Wm);e.setAttribute("lineDistance",new gt(n,1))}else Qe("LineSegments.computeLineDistances(): Computation only possible with non-indexed BufferGeometry.");return this}}class JM extends Ai{constructor(e,t){super(e,t),this.isLineLoop=!0,this.type="LineLoop"}}class q_ extends Cs{constructor(e){super(),this.isPointsMaterial=!0,this.type="PointsMaterial",this.color=new ft(16777215),this.map=null,this.alphaMap=null,this.size=1,this.sizeAttenuation=!0,this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.alphaMap=e.alphaMap,this.size=e.size,this.sizeAttenuation=e.sizeAttenuation,this.fog=e.fog,this}}const Xm=new St,wf=new Oa,yl=new Dr,Sl=new H;class jM extends on{constructor(e=new Xt,t=new q_){super(),this.isPoints=!0,this.type="Points",this.geometry=e,this.material=t,this.morphTargetDictionary=void 0,this.morphTargetInfluences=void 0,this.updateMorphTargets()}copy(e,t){return super.copy(e,t),e.morphTargetInfluences!==void 0?this.morphTargetInfluences=e.morphTargetInfluences.slice():this.morphTargetInfluences=void 0,e.morphTargetDictionary!==void 0?this.morphTargetDictionary=Object.assign({},e.morphTargetDictionary):this.morphTargetDictionary=void 0,this.material=Array.isArray(e.material)?e.material.slice():e.material,this.geometry=e.geometry,this}intersectsFrustum(e){return e.intersectsObject(this)}raycast(e,t){const n=this.geometry,r=this.matrixWorld,s=e.params.Points.threshold,o=n.drawRange;if(n.boundingSphere===null&&n.computeBoundingSphere(),yl.copy(n.boundingSphere),yl.applyMatrix4(r),yl.radius+=s,e.ray.intersectsSphere(yl)===!1)return;Xm.copy(r).invert(),wf.copy(e.ray).applyMatrix4(Xm);const a=s/((this.scale.x+this.scale.y+this.scale.z)/3),c=a*a,l=n.index,d=n.attributes.position;if(l!==null){const f=Math.max(0,o.start),p=Math.min(l.count,o.start+o.count);for(let m=f,E=p;m<E;m++){const g=l.getX(m);Sl.fromBufferAttribute(d,g),Ym(Sl,g,c,r,e,t,this)}}else{const f=Math.max(0,o.start),p=Math.min(d.count,o.start+o.count);for(let m=f,E=p;m<E;m++)Sl.fromBufferAttribute(d,m),Ym(Sl,m,c,r,e,t,this)}}updateMorphTargets(){const t=this.geometry.morphAttributes,n=Object.keys(t);if(n.length>0){const r=t[n[0]];if(r!==void 0){this.morphTargetInfluences=[],this.morphTargetDictionary={};for(let s=0,o=r.length;s<o;s++){const a=r[s].name||String(s);this.morphTargetInfluences.push(0),this.morphTargetDictionary[a]=s}}}}}function Ym(i,e,t,n,r,s,o){const a=wf.distanceSqToPoint(i);if(a<t){const c=new H;wf.closestPointToPoint(i,c),c.applyMatrix4(n);const l=r.ray.origin.distanceTo(c);if(l<r.near||l>r.far)return;s.push({distance:l,distanceToRay:Math.sqrt(a),point:c,index:e,face:null,faceIndex:null,barycoord:null,object:o})}}class $_ extends ii{constructor(e=[],t=bo,n,r,s,o,a,c,l,h){super(e,t,n,r,s,o,a,c,l,h),this.isCubeTexture=!0,this.flipY=!1}get images(){return this.image}set images(e){this.image=e}}class wo extends ii{constructor(e,t,n=cr,r,s,o,a=Vn,c=Vn,l,h=ns,d=1){if(h!==ns&&h!==jr)throw new Error("THREE.DepthTexture: format must be either THREE.DepthFormat or THREE.DepthStencilFormat");const f={width:e,height:t,depth:d};super(f,r,s,o,a,c,h,n,l),this.isDepthTexture=!0,this.flipY=!1,this.generateMipmaps=!1,this.compareFunction=null}copy(e){return super.copy(e),this.source=new ud(Object.assign({},e.image)),this.compareFunction=e.compareFunction,this}toJSON(e){const t=super.toJSON(e);return t.compareFunction=this.compareFunction,t}}class Z_ extends wo{constructor(e,t=cr,n=bo,r,s,o=Vn,a=Vn,c,l=ns){const h={width:e,height:e,depth:1},d=[h,h,h,h,h,h];super(e,e,t,n,r,s,o,a,c,l),this.image=d,this.isCubeDepthTexture=!0,this.isCubeTexture=!0}get images(){return this.image}set images(e){this.image=e}}class K_ extends ii{constructor(e=null){super(),this.sourceTexture=e,this.isExternalTexture=!0}copy(e){return super.copy(e),this.sourceTexture=e.sourceTexture,this}}class rn extends Xt{constructor(e=1,t=1,n=1,r=1,s=1,o=1){super(),this.type="BoxGeometry",this.parameters={width:e,height:t,depth:n,widthSegments:r,heightSegments:s,depthSegments:o};const a=this;r=Math.floor(r),s=Math.floor(s),o=Math.floor(o);const c=[],l=[],h=[],d=[];let f=0,p=0;m("z","y","x",-1,-1,n,t,e,o,s,0),m("z","y","x",1,-1,n,t,-e,o,s,1),m("x","z","y",1,1,e,n,t,r,o,2),m("x","z","y",1,-1,e,n,-t,r,o,3),m("x","y","z",1,-1,e,t,n,r,s,4),m("x","y","z",-1,-1,e,t,-n,r,s,5),this.setIndex(c),this.setAttribute("position",new gt(l,3)),this.setAttribute("normal",new gt(h,3)),this.setAttribute("uv",new gt(d,2));function m(E,g,_,M,S,b,C,R,v,A,B){const D=b/v,O=C/A,W=b/2,j=C/2,F=R/2,Y=v+1,ie=A+1;let $=0,re=0;const ne=new H;for(let K=0;K<ie;K++){const se=K*O-j;for(let de=0;de<Y;de++){const he=de*D-W;ne[E]=he*M,ne[g]=se*S,ne[_]=F,l.push(ne.x,ne.y,ne.z),ne[E]=0,ne[g]=0,ne[_]=R>0?1:-1,h.push(ne.x,ne.y,ne.z),d.push(de/v),d.push(1-K/A),$+=1}}for(let K=0;K<A;K++)for(let se=0;se<v;se++){const de=f+se+Y*K,he=f+se+Y*(K+1),ae=f+(se+1)+Y*(K+1),_e=f+(se+1)+Y*K;c.push(de,he,_e),c.push(he,ae,_e),re+=6}a.addGroup(p,re,B),p+=re,f+=$}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new rn(e.width,e.height,e.depth,e.widthSegments,e.heightSegments,e.depthSegments)}}class Hn extends Xt{constructor(e=1,t=1,n=1,r=32,s=1,o=!1,a=0,c=Math.PI*2){super(),this.type="CylinderGeometry",this.parameters={radiusTop:e,radiusBottom:t,height:n,radialSegments:r,heightSegments:s,openEnded:o,thetaStart:a,thetaLength:c};const l=this;r=Math.floor(r),s=Math.floor(s);const h=[],d=[],f=[],p=[];let m=0;const E=[],g=n/2;let _=0;M(),o===!1&&(e>0&&S(!0),t>0&&S(!1)),this.setIndex(h),this.setAttribute("position",new gt(d,3)),this.setAttribute("normal",new gt(f,3)),this.setAttribute("uv",new gt(p,2));function M(){const b=new H,C=new H;let R=0;const v=(t-e)/n;for(let A=0;A<=s;A++){const B=[],D=A/s,O=D*(t-e)+e;for(let W=0;W<=r;W++){const j=W/r,F=j*c+a,Y=Math.sin(F),ie=Math.cos(F);C.x=O*Y,C.y=-D*n+g,C.z=O*ie,d.push(C.x,C.y,C.z),b.set(Y,v,ie).normalize(),f.push(b.x,b.y,b.z),p.push(j,1-D),B.push(m++)}E.push(B)}for(let A=0;A<r;A++)for(let B=0;B<s;B++){const D=E[B][A],O=E[B+1][A],W=E[B+1][A+1],j=E[B][A+1];(e>0||B!==0)&&(h.push(D,O,j),R+=3),(t>0||B!==s-1)&&(h.push(O,W,j),R+=3)}l.addGroup(_,R,0),_+=R}function S(b){const C=m,R=new Ue,v=new H;let A=0;const B=b===!0?e:t,D=b===!0?1:-1;for(let W=1;W<=r;W++)d.push(0,g*D,0),f.push(0,D,0),p.push(.5,.5),m++;const O=m;for(let W=0;W<=r;W++){const F=W/r*c+a,Y=Math.cos(F),ie=Math.sin(F);v.x=B*ie,v.y=g*D,v.z=B*Y,d.push(v.x,v.y,v.z),f.push(0,D,0),R.x=Y*.5+.5,R.y=ie*.5*D+.5,p.push(R.x,R.y),m++}for(let W=0;W<r;W++){const j=C+W,F=O+W;b===!0?h.push(F,F+1,j):h.push(F+1,F,j),A+=3}l.addGroup(_,A,b===!0?1:2),_+=A}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new Hn(e.radiusTop,e.radiusBottom,e.height,e.radialSegments,e.heightSegments,e.openEnded,e.thetaStart,e.thetaLength)}}class dd extends Hn{constructor(e=1,t=1,n=32,r=1,s=!1,o=0,a=Math.PI*2){super(0,e,t,n,r,s,o,a),this.type="ConeGeometry",this.parameters={radius:e,height:t,radialSegments:n,heightSegments:r,openEnded:s,thetaStart:o,thetaLength:a}}static fromJSON(e){return new dd(e.radius,e.height,e.radialSegments,e.heightSegments,e.openEnded,e.thetaStart,e.thetaLength)}}class pd extends Xt{constructor(e=[],t=[],n=1,r=0){super(),this.type="PolyhedronGeometry",this.parameters={vertices:e,indices:t,radius:n,detail:r};const s=[],o=[];a(r),l(n),h(),this.setAttribute("position",new gt(s,3)),this.setAttribute("normal",new gt(s.slice(),3)),this.setAttribute("uv",new gt(o,2)),r===0?this.computeVertexNormals():this.normalizeNormals();function a(M){const S=new H,b=new H,C=new H;for(let R=0;R<t.length;R+=3)p(t[R+0],S),p(t[R+1],b),p(t[R+2],C),c(S,b,C,M)}function c(M,S,b,C){const R=C+1,v=[];for(let A=0;A<=R;A++){v[A]=[];const B=M.clone().lerp(b,A/R),D=S.clone().lerp(b,A/R),O=R-A;for(let W=0;W<=O;W++)W===0&&A===R?v[A][W]=B:v[A][W]=B.clone().lerp(D,W/O)}for(let A=0;A<R;A++)for(let B=0;B<2*(R-A)-1;B++){const D=Math.floor(B/2);B%2===0?(f(v[A][D+1]),f(v[A+1][D]),f(v[A][D])):(f(v[A][D+1]),f(v[A+1][D+1]),f(v[A+1][D]))}}function l(M){const S=new H;for(let b=0;b<s.length;b+=3)S.x=s[b+0],S.y=s[b+1],S.z=s[b+2],S.normalize().multiplyScalar(M),s[b+0]=S.x,s[b+1]=S.y,s[b+2]=S.z}function h(){const M=new H;for(let S=0;S<s.length;S+=3){M.x=s[S+0],M.y=s[S+1],M.z=s[S+2];const b=g(M)/2/Math.PI+.5,C=_(M)/Math.PI+.5;o.push(b,1-C)}m(),d()}function d(){for(let M=0;M<o.length;M+=6){const S=o[M+0],b=o[M+2],C=o[M+4],R=Math.max(S,b,C),v=Math.min(S,b,C);R>.9&&v<.1&&(S<.2&&(o[M+0]+=1),b<.2&&(o[M+2]+=1),C<.2&&(o[M+4]+=1))}}function f(M){s.push(M.x,M.y,M.z)}function p(M,S){const b=M*3;S.x=e[b+0],S.y=e[b+1],S.z=e[b+2]}function m(){const M=new H,S=new H,b=new H,C=new H,R=new Ue,v=new Ue,A=new Ue;for(let B=0,D=0;B<s.length;B+=9,D+=6){M.set(s[B+0],s[B+1],s[B+2]),S.set(s[B+3],s[B+4],s[B+5]),b.set(s[B+6],s[B+7],s[B+8]),R.set(o[D+0],o[D+1]),v.set(o[D+2],o[D+3]),A.set(o[D+4],o[D+5]),C.copy(M).add(S).add(b).divideScalar(3);const O=g(C);E(R,D+0,M,O),E(v,D+2,S,O),E(A,D+4,b,O)}}function E(M,S,b,C){C<0&&M.x===1&&(o[S]=M.x-1),b.x===0&&b.z===0&&(o[S]=C/2/Math.PI+.5)}function g(M){return Math.atan2(M.z,-M.x)}function _(M){return Math.atan2(-M.y,Math.sqrt(M.x*M.x+M.z*M.z))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new pd(e.vertices,e.indices,e.radius,e.detail)}}const Ml=new H,bl=new H,nh=new H,El=new Pi;class qm extends Xt{constructor(e=null,t=1){if(super(),this.type="EdgesGeometry",this.parameters={geometry:e,thresholdAngle:t},e!==null){const r=Math.pow(10,4),s=Math.cos(_o*t),o=e.getIndex(),a=e.getAttribute("position"),c=o?o.count:a.count,l=[0,0,0],h=["a","b","c"],d=new Array(3),f=new Map,p=[];for(let m=0;m<c;m+=3){o?(l[0]=o.getX(m),l[1]=o.getX(m+1),l[2]=o.getX(m+2)):(l[0]=m,l[1]=m+1,l[2]=m+2);const{a:E,b:g,c:_}=El;if(E.fromBufferAttribute(a,l[0]),g.fromBufferAttribute(a,l[1]),_.fromBufferAttribute(a,l[2]),El.getNormal(nh),d[0]=`${Math.round(E.x*r)},${Math.round(E.y*r)},${Math.round(E.z*r)}`,d[1]=`${Math.round(g.x*r)},${Math.round(g.y*r)},${Math.round(g.z*r)}`,d[2]=`${Math.round(_.x*r)},${Math.round(_.y*r)},${Math.round(_.z*r)}`,!(d[0]===d[1]||d[1]===d[2]||d[2]===d[0]))for(let M=0;M<3;M++){const S=(M+1)%3,b=d[M],C=d[S],R=El[h[M]],v=El[h[S]],A=`${b}_${C}`,B=`${C}_${b}`,D=f.get(B);D?(nh.dot(D.normal)<=s&&(p.push(R.x,R.y,R.z),p.push(v.x,v.y,v.z)),f.set(B,null)):f.has(A)||f.set(A,{index0:l[M],index1:l[S],normal:nh.clone()})}}for(const m of f.values())if(m){const{index0:E,index1:g}=m;Ml.fromBufferAttribute(a,E),bl.fromBufferAttribute(a,g),p.push(Ml.x,Ml.y,Ml.z),p.push(bl.x,bl.y,bl.z)}this.setAttribute("position",new gt(p,3))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}}class fr{constructor(){this.type="Curve",this.arcLengthDivisions=200,this.needsUpdate=!1,this.cacheArcLengths=null}getPoint(){Qe("Curve: .getPoint() not implemented.")}getPointAt(e,t){const n=this.getUtoTmapping(e);return this.getPoint(n,t)}getPoints(e=5){const t=[];for(let n=0;n<=e;n++)t.push(this.getPoint(n/e));return t}getSpacedPoints(e=5){const t=[];for(let n=0;n<=e;n++)t.push(this.getPointAt(n/e));return t}getLength(){const e=this.getLengths();return e[e.length-1]}getLengths(e=this.arcLengthDivisions){if(this.cacheArcLengths&&this.cacheArcLengths.length===e+1&&!this.needsUpdate)return this.cacheArcLengths;this.needsUpdate=!1;const t=[];let n,r=this.getPoint(0),s=0;t.push(0);for(let o=1;o<=e;o++)n=this.getPoint(o/e),s+=n.distanceTo(r),t.push(s),r=n;return this.cacheArcLengths=t,t}updateArcLengths(){this.needsUpdate=!0,this.getLengths()}getUtoTmapping(e,t=null){const n=this.getLengths();let r=0;const s=n.length;let o;t?o=t:o=e*n[s-1];let a=0,c=s-1,l;for(;a<=c;)if(r=Math.floor(a+(c-a)/2),l=n[r]-o,l<0)a=r+1;else if(l>0)c=r-1;else{c=r;break}if(r=c,n[r]===o)return r/(s-1);const h=n[r],f=n[r+1]-h,p=(o-h)/f;return(r+p)/(s-1)}getTangent(e,t){let r=e-1e-4,s=e+1e-4;r<0&&(r=0),s>1&&(s=1);const o=this.getPoint(r),a=this.getPoint(s),c=t||(o.isVector2?new Ue:new H);return c.copy(a).sub(o).normalize(),c}getTangentAt(e,t){const n=this.getUtoTmapping(e);return this.getTangent(n,t)}computeFrenetFrames(e,t=!1){const n=new H,r=[],s=[],o=[],a=new H,c=new St;for(let p=0;p<=e;p++){const m=p/e;r[p]=this.getTangentAt(m,new H)}s[0]=new H,o[0]=new H;let l=Number.MAX_VALUE;const h=Math.abs(r[0].x),d=Math.abs(r[0].y),f=Math.abs(r[0].z);h<=l&&(l=h,n.set(1,0,0)),d<=l&&(l=d,n.set(0,1,0)),f<=l&&n.set(0,0,1),a.crossVectors(r[0],n).normalize(),s[0].crossVectors(r[0],a),o[0].crossVectors(r[0],s[0]);for(let p=1;p<=e;p++){if(s[p]=s[p-1].clone(),o[p]=o[p-1].clone(),a.crossVectors(r[p-1],r[p]),a.length()>Number.EPSILON){a.normalize();const m=Math.acos(st(r[p-1].dot(r[p]),-1,1));s[p].applyMatrix4(c.makeRotationAxis(a,m))}o[p].crossVectors(r[p],s[p])}if(t===!0){let p=Math.acos(st(s[0].dot(s[e]),-1,1));p/=e,r[0].dot(a.crossVectors(s[0],s[e]))>0&&(p=-p);for(let m=1;m<=e;m++)s[m].applyMatrix4(c.makeRotationAxis(r[m],p*m)),o[m].crossVectors(r[m],s[m])}return{tangents:r,normals:s,binormals:o}}clone(){return new this.constructor().copy(this)}copy(e){return this.arcLengthDivisions=e.arcLengthDivisions,this.cacheArcLengths=null,this}toJSON(){const e={metadata:{version:4.7,type:"Curve",generator:"Curve.toJSON"}};return e.arcLengthDivisions=this.arcLengthDivisions,e.type=this.type,e}fromJSON(e){return this.arcLengthDivisions=e.arcLengthDivisions,this.cacheArcLengths=null,this}}class md extends fr{constructor(e=0,t=0,n=1,r=1,s=0,o=Math.PI*2,a=!1,c=0){super(),this.isEllipseCurve=!0,this.type="EllipseCurve",this.aX=e,this.aY=t,this.xRadius=n,this.yRadius=r,this.aStartAngle=s,this.aEndAngle=o,this.aClockwise=a,this.aRotation=c}getPoint(e,t=new Ue){const n=t,r=Math.PI*2;let s=this.aEndAngle-this.aStartAngle;const o=Math.abs(s)<Number.EPSILON;for(;s<0;)s+=r;for(;s>r;)s-=r;s<Number.EPSILON&&(o?s=0:s=r),this.aClockwise===!0&&!o&&(s===r?s=-r:s=s-r);const a=this.aStartAngle+e*s;let c=this.aX+this.xRadius*Math.cos(a),l=this.aY+this.yRadius*Math.sin(a);if(this.aRotation!==0){const h=Math.cos(this.aRotation),d=Math.sin(this.aRotation),f=c-this.aX,p=l-this.aY;c=f*h-p*d+this.aX,l=f*d+p*h+this.aY}return n.set(c,l)}copy(e){return super.copy(e),this.aX=e.aX,this.aY=e.aY,this.xRadius=e.xRadius,this.yRadius=e.yRadius,this.aStartAngle=e.aStartAngle,this.aEndAngle=e.aEndAngle,this.aClockwise=e.aClockwise,this.aRotation=e.aRotation,this}toJSON(){const e=super.toJSON();return e.aX=this.aX,e.aY=this.aY,e.xRadius=this.xRadius,e.yRadius=this.yRadius,e.aStartAngle=this.aStartAngle,e.aEndAngle=this.aEndAngle,e.aClockwise=this.aClockwise,e.aRotation=this.aRotation,e}fromJSON(e){return super.fromJSON(e),this.aX=e.aX,this.aY=e.aY,this.xRadius=e.xRadius,this.yRadius=e.yRadius,this.aStartAngle=e.aStartAngle,this.aEndAngle=e.aEndAngle,this.aClockwise=e.aClockwise,this.aRotation=e.aRotation,this}}class QM extends md{constructor(e,t,n,r,s,o){super(e,t,n,n,r,s,o),this.isArcCurve=!0,this.type="ArcCurve"}}function gd(){let i=0,e=0,t=0,n=0;function r(s,o,a,c){i=s,e=a,t=-3*s+3*o-2*a-c,n=2*s-2*o+a+c}return{initCatmullRom:function(s,o,a,c,l){r(o,a,l*(a-s),l*(c-o))},initNonuniformCatmullRom:function(s,o,a,c,l,h,d){let f=(o-s)/l-(a-s)/(l+h)+(a-o)/h,p=(a-o)/h-(c-o)/(h+d)+(c-a)/d;f*=h,p*=h,r(o,a,f,p)},calc:function(s){const o=s*s,a=o*s;return i+e*s+t*o+n*a}}}const $m=new H,Zm=new H,ih=new gd,rh=new gd,sh=new gd;class eb extends fr{constructor(e=[],t=!1,n="centripetal",r=.5){super(),this.isCatmullRomCurve3=!0,this.type="CatmullRomCurve3",this.points=e,this.closed=t,this.curveType=n,this.tension=r}getPoint(e,t=new H){const n=t,r=this.points,s=r.length,o=(s-(this.closed?0:1))*e;let a=Math.floor(o),c=o-a;this.closed?a+=a>0?0:(Math.floor(Math.abs(a)/s)+1)*s:c===0&&a===s-1&&(a=s-2,c=1);let l,h;this.closed||a>0?l=r[(a-1)%s]:(Zm.subVectors(r[0],r[1]).add(r[0]),l=Zm);const d=r[a%s],f=r[(a+1)%s];if(this.closed||a+2<s?h=r[(a+2)%s]:($m.subVectors(r[s-1],r[s-2]).add(r[s-1]),h=$m),this.curveType==="centripetal"||this.curveType==="chordal"){const p=this.curveType==="chordal"?.5:.25;let m=Math.pow(l.distanceToSquared(d),p),E=Math.pow(d.distanceToSquared(f),p),g=Math.pow(f.distanceToSquared(h),p);E<1e-4&&(E=1),m<1e-4&&(m=E),g<1e-4&&(g=E),ih.initNonuniformCatmullRom(l.x,d.x,f.x,h.x,m,E,g),rh.initNonuniformCatmullRom(l.y,d.y,f.y,h.y,m,E,g),sh.initNonuniformCatmullRom(l.z,d.z,f.z,h.z,m,E,g)}else this.curveType==="catmullrom"&&(ih.initCatmullRom(l.x,d.x,f.x,h.x,this.tension),rh.initCatmullRom(l.y,d.y,f.y,h.y,this.tension),sh.initCatmullRom(l.z,d.z,f.z,h.z,this.tension));return n.set(ih.calc(c),rh.calc(c),sh.calc(c)),n}copy(e){super.copy(e),this.points=[];for(let t=0,n=e.points.length;t<n;t++){const r=e.points[t];this.points.push(r.clone())}return this.closed=e.closed,this.curveType=e.curveType,this.tension=e.tension,this}toJSON(){const e=super.toJSON();e.points=[];for(let t=0,n=this.points.length;t<n;t++){const r=this.points[t];e.points.push(r.toArray())}return e.closed=this.closed,e.curveType=this.curveType,e.tension=this.tension,e}fromJSON(e){super.fromJSON(e),this.points=[];for(let t=0,n=e.points.length;t<n;t++){const r=e.points[t];this.points.push(new H().fromArray(r))}return this.closed=e.closed,this.curveType=e.curveType,this.tension=e.tension,this}}function Km(i,e,t,n,r){const s=(n-e)*.5,o=(r-t)*.5,a=i*i,c=i*a;return(2*t-2*n+s+o)*c+(-3*t+3*n-2*s-o)*a+s*i+t}function tb(i,e){const t=1-i;return t*t*e}function nb(i,e){return 2*(1-i)*i*e}function ib(i,e){return i*i*e}function va(i,e,t,n){return tb(i,e)+nb(i,t)+ib(i,n)}function rb(i,e){const t=1-i;return t*t*t*e}function sb(i,e){const t=1-i;return 3*t*t*i*e}function ob(i,e){return 3*(1-i)*i*i*e}function ab(i,e){return i*i*i*e}function xa(i,e,t,n,r){return rb(i,e)+sb(i,t)+ob(i,n)+ab(i,r)}class J_ extends fr{constructor(e=new Ue,t=new Ue,n=new Ue,r=new Ue){super(),this.isCubicBezierCurve=!0,this.type="CubicBezierCurve",this.v0=e,this.v1=t,this.v2=n,this.v3=r}getPoint(e,t=new Ue){const n=t,r=this.v0,s=this.v1,o=this.v2,a=this.v3;return n.set(xa(e,r.x,s.x,o.x,a.x),xa(e,r.y,s.y,o.y,a.y)),n}copy(e){return super.copy(e),this.v0.copy(e.v0),this.v1.copy(e.v1),this.v2.copy(e.v2),this.v3.copy(e.v3),this}toJSON(){const e=super.toJSON();return e.v0=this.v0.toArray(),e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e.v3=this.v3.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v0.fromArray(e.v0),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this.v3.fromArray(e.v3),this}}class lb extends fr{constructor(e=new H,t=new H,n=new H,r=new H){super(),this.isCubicBezierCurve3=!0,this.type="CubicBezierCurve3",this.v0=e,this.v1=t,this.v2=n,this.v3=r}getPoint(e,t=new H){const n=t,r=this.v0,s=this.v1,o=this.v2,a=this.v3;return n.set(xa(e,r.x,s.x,o.x,a.x),xa(e,r.y,s.y,o.y,a.y),xa(e,r.z,s.z,o.z,a.z)),n}copy(e){return super.copy(e),this.v0.copy(e.v0),this.v1.copy(e.v1),this.v2.copy(e.v2),this.v3.copy(e.v3),this}toJSON(){const e=super.toJSON();return e.v0=this.v0.toArray(),e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e.v3=this.v3.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v0.fromArray(e.v0),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this.v3.fromArray(e.v3),this}}class j_ extends fr{constructor(e=new Ue,t=new Ue){super(),this.isLineCurve=!0,this.type="LineCurve",this.v1=e,this.v2=t}getPoint(e,t=new Ue){const n=t;return e===1?n.copy(this.v2):(n.copy(this.v2).sub(this.v1),n.multiplyScalar(e).add(this.v1)),n}getPointAt(e,t){return this.getPoint(e,t)}getTangent(e,t=new Ue){return t.subVectors(this.v2,this.v1).normalize()}getTangentAt(e,t){return this.getTangent(e,t)}copy(e){return super.copy(e),this.v1.copy(e.v1),this.v2.copy(e.v2),this}toJSON(){const e=super.toJSON();return e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this}}class cb extends fr{constructor(e=new H,t=new H){super(),this.isLineCurve3=!0,this.type="LineCurve3",this.v1=e,this.v2=t}getPoint(e,t=new H){const n=t;return e===1?n.copy(this.v2):(n.copy(this.v2).sub(this.v1),n.multiplyScalar(e).add(this.v1)),n}getPointAt(e,t){return this.getPoint(e,t)}getTangent(e,t=new H){return t.subVectors(this.v2,this.v1).normalize()}getTangentAt(e,t){return this.getTangent(e,t)}copy(e){return super.copy(e),this.v1.copy(e.v1),this.v2.copy(e.v2),this}toJSON(){const e=super.toJSON();return e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this}}class Q_ extends fr{constructor(e=new Ue,t=new Ue,n=new Ue){super(),this.isQuadraticBezierCurve=!0,this.type="QuadraticBezierCurve",this.v0=e,this.v1=t,this.v2=n}getPoint(e,t=new Ue){const n=t,r=this.v0,s=this.v1,o=this.v2;return n.set(va(e,r.x,s.x,o.x),va(e,r.y,s.y,o.y)),n}copy(e){return super.copy(e),this.v0.copy(e.v0),this.v1.copy(e.v1),this.v2.copy(e.v2),this}toJSON(){const e=super.toJSON();return e.v0=this.v0.toArray(),e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v0.fromArray(e.v0),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this}}class ub extends fr{constructor(e=new H,t=new H,n=new H){super(),this.isQuadraticBezierCurve3=!0,this.type="QuadraticBezierCurve3",this.v0=e,this.v1=t,this.v2=n}getPoint(e,t=new H){const n=t,r=this.v0,s=this.v1,o=this.v2;return n.set(va(e,r.x,s.x,o.x),va(e,r.y,s.y,o.y),va(e,r.z,s.z,o.z)),n}copy(e){return super.copy(e),this.v0.copy(e.v0),this.v1.copy(e.v1),this.v2.copy(e.v2),this}toJSON(){const e=super.toJSON();return e.v0=this.v0.toArray(),e.v1=this.v1.toArray(),e.v2=this.v2.toArray(),e}fromJSON(e){return super.fromJSON(e),this.v0.fromArray(e.v0),this.v1.fromArray(e.v1),this.v2.fromArray(e.v2),this}}class ev extends fr{constructor(e=[]){super(),this.isSplineCurve=!0,this.type="SplineCurve",this.points=e}getPoint(e,t=new Ue){const n=t,r=this.points,s=(r.length-1)*e,o=Math.floor(s),a=s-o,c=r[o===0?o:o-1],l=r[o],h=r[o>r.length-2?r.length-1:o+1],d=r[o>r.length-3?r.length-1:o+2];return n.set(Km(a,c.x,l.x,h.x,d.x),Km(a,c.y,l.y,h.y,d.y)),n}copy(e){super.copy(e),this.points=[];for(let t=0,n=e.points.length;t<n;t++){const r=e.points[t];this.points.push(r.clone())}return this}toJSON(){const e=super.toJSON();e.points=[];for(let t=0,n=this.points.length;t<n;t++){const r=this.points[t];e.points.push(r.toArray())}return e}fromJSON(e){super.fromJSON(e),this.points=[];for(let t=0,n=e.points.length;t<n;t++){const r=e.points[t];this.points.push(new Ue().fromArray(r))}return this}}var Jm=Object.freeze({__proto__:null,ArcCurve:QM,CatmullRomCurve3:eb,CubicBezierCurve:J_,CubicBezierCurve3:lb,EllipseCurve:md,LineCurve:j_,LineCurve3:cb,QuadraticBezierCurve:Q_,QuadraticBezierCurve3:ub,SplineCurve:ev});class hb extends fr{constructor(){super(),this.type="CurvePath",this.curves=[],this.autoClose=!1,this.cacheLengths=null}add(e){this.curves.push(e)}closePath(){const e=this.curves[0].getPoint(0),t=this.curves[this.curves.length-1].getPoint(1);if(!e.equals(t)){const n=e.isVector2===!0?"LineCurve":"LineCurve3";this.curves.push(new Jm[n](t,e))}return this}getPoint(e,t){const n=e*this.getLength(),r=this.getCurveLengths();let s=0;for(;s<r.length;){if(r[s]>=n){const o=r[s]-n,a=this.curves[s],c=a.getLength(),l=c===0?0:1-o/c;return a.getPointAt(l,t)}s++}return null}getLength(){const e=this.getCurveLengths();return e[e.length-1]}updateArcLengths(){this.needsUpdate=!0,this.cacheLengths=null,this.getCurveLengths()}getCurveLengths(){if(this.cacheLengths&&this.cacheLengths.length===this.curves.length)return this.cacheLengths;const e=[];let t=0;for(let n=0,r=this.curves.length;n<r;n++)t+=this.curves[n].getLength(),e.push(t);return this.cacheLengths=e,e}getSpacedPoints(e=40){const t=[];for(let n=0;n<=e;n++)t.push(this.getPoint(n/e));return this.autoClose&&t.push(t[0]),t}getPoints(e=12){const t=[];let n;for(let r=0,s=this.curves;r<s.length;r++){const o=s[r],a=o.isEllipseCurve?e*2:o.isLineCurve||o.isLineCurve3?1:o.isSplineCurve?e*o.points.length:e,c=o.getPoints(a);for(let l=0;l<c.length;l++){const h=c[l];n&&n.equals(h)||(t.push(h),n=h)}}return this.autoClose&&t.length>1&&!t[t.length-1].equals(t[0])&&t.push(t[0]),t}copy(e){super.copy(e),this.curves=[];for(let t=0,n=e.curves.length;t<n;t++){const r=e.curves[t];this.curves.push(r.clone())}return this.autoClose=e.autoClose,this.cacheLengths=null,this}toJSON(){const e=super.toJSON();e.autoClose=this.autoClose,e.curves=[];for(let t=0,n=this.curves.length;t<n;t++){const r=this.curves[t];e.curves.push(r.toJSON())}return e}fromJSON(e){super.fromJSON(e),this.autoClose=e.autoClose,this.curves=[];for(let t=0,n=e.curves.length;t<n;t++){const r=e.curves[t];this.curves.push(new Jm[r.type]().fromJSON(r))}return this.cacheLengths=null,this}}class jm extends hb{constructor(e){super(),this.type="Path",this.currentPoint=new Ue,e&&this.setFromPoints(e)}setFromPoints(e){this.moveTo(e[0].x,e[0].y);for(let t=1,n=e.length;t<n;t++)this.lineTo(e[t].x,e[t].y);return this}moveTo(e,t){return this.currentPoint.set(e,t),this}lineTo(e,t){const n=new j_(this.currentPoint.clone(),new Ue(e,t));return this.curves.push(n),this.currentPoint.set(e,t),this}quadraticCurveTo(e,t,n,r){const s=new Q_(this.currentPoint.clone(),new Ue(e,t),new Ue(n,r));return this.curves.push(s),this.currentPoint.set(n,r),this}bezierCurveTo(e,t,n,r,s,o){const a=new J_(this.currentPoint.clone(),new Ue(e,t),new Ue(n,r),new Ue(s,o));return this.curves.push(a),this.currentPoint.set(s,o),this}splineThru(e){const t=[this.currentPoint.clone()].concat(e),n=new ev(t);return this.curves.push(n),this.currentPoint.copy(e[e.length-1]),this}arc(e,t,n,r,s,o){const a=this.currentPoint.x,c=this.currentPoint.y;return this.absarc(e+a,t+c,n,r,s,o),this}absarc(e,t,n,r,s,o){return this.absellipse(e,t,n,n,r,s,o),this}ellipse(e,t,n,r,s,o,a,c){const l=this.currentPoint.x,h=this.currentPoint.y;return this.absellipse(e+l,t+h,n,r,s,o,a,c),this}absellipse(e,t,n,r,s,o,a,c){const l=new md(e,t,n,r,s,o,a,c);if(this.curves.length>0){const d=l.getPoint(0);d.equals(this.currentPoint)||this.lineTo(d.x,d.y)}this.curves.push(l);const h=l.getPoint(1);return this.currentPoint.copy(h),this}copy(e){return super.copy(e),this.currentPoint.copy(e.currentPoint),this}toJSON(){const e=super.toJSON();return e.currentPoint=this.currentPoint.toArray(),e}fromJSON(e){return super.fromJSON(e),this.currentPoint.fromArray(e.currentPoint),this}}class tv extends jm{constructor(e){super(e),this.uuid=Lr(),this.type="Shape",this.holes=[]}getPointsHoles(e){const t=[];for(let n=0,r=this.holes.length;n<r;n++)t[n]=this.holes[n].getPoints(e);return t}extractPoints(e){return{shape:this.getPoints(e),holes:this.getPointsHoles(e)}}copy(e){super.copy(e),this.holes=[];for(let t=0,n=e.holes.length;t<n;t++){const r=e.holes[t];this.holes.push(r.clone())}return this}toJSON(){const e=super.toJSON();e.uuid=this.uuid,e.holes=[];for(let t=0,n=this.holes.length;t<n;t++){const r=this.holes[t];e.holes.push(r.toJSON())}return e}fromJSON(e){super.fromJSON(e),this.uuid=e.uuid,this.holes=[];for(let t=0,n=e.holes.length;t<n;t++){const r=e.holes[t];this.holes.push(new jm().fromJSON(r))}return this}}function fb(i,e,t=2){const n=e&&e.length,r=n?e[0]*t:i.length;let s=nv(i,0,r,t,!0);const o=[];if(!s||s.next===s.prev)return o;let a,c,l;if(n&&(s=_b(i,e,s,t)),i.length>80*t){a=i[0],c=i[1];let h=a,d=c;for(let f=t;f<r;f+=t){const p=i[f],m=i[f+1];p<a&&(a=p),m<c&&(c=m),p>h&&(h=p),m>d&&(d=m)}l=Math.max(h-a,d-c),l=l!==0?32767/l:0}return Pa(s,o,t,a,c,l,0),o}function nv(i,e,t,n,r){let s;if(r===Rb(i,e,t,n)>0)for(let o=e;o<t;o+=n)s=Qm(o/n|0,i[o],i[o+1],s);else for(let o=t-n;o>=e;o-=n)s=Qm(o/n|0,i[o],i[o+1],s);return s&&Ao(s,s.next)&&(Da(s),s=s.next),s}function As(i,e){if(!i)return i;e||(e=i);let t=i,n;do if(n=!1,!t.steiner&&(Ao(t,t.next)||sn(t.prev,t,t.next)===0)){if(Da(t),t=e=t.prev,t===t.next)break;n=!0}else t=t.next;while(n||t!==e);return e}function Pa(i,e,t,n,r,s,o){if(!i)return;!o&&s&&Mb(i,n,r,s);let a=i;for(;i.prev!==i.next;){const c=i.prev,l=i.next;if(s?pb(i,n,r,s):db(i)){e.push(c.i,i.i,l.i),Da(i),i=l.next,a=l.next;continue}if(i=l,i===a){o?o===1?(i=mb(As(i),e),Pa(i,e,t,n,r,s,2)):o===2&&gb(i,e,t,n,r,s):Pa(As(i),e,t,n,r,s,1);break}}}function db(i){const e=i.prev,t=i,n=i.next;if(sn(e,t,n)>=0)return!1;const r=e.x,s=t.x,o=n.x,a=e.y,c=t.y,l=n.y,h=Math.min(r,s,o),d=Math.min(a,c,l),f=Math.max(r,s,o),p=Math.max(a,c,l);let m=n.next;for(;m!==e;){if(m.x>=h&&m.x<=f&&m.y>=d&&m.y<=p&&aa(r,a,s,c,o,l,m.x,m.y)&&sn(m.prev,m,m.next)>=0)return!1;m=m.next}return!0}function pb(i,e,t,n){const r=i.prev,s=i,o=i.next;if(sn(r,s,o)>=0)return!1;const a=r.x,c=s.x,l=o.x,h=r.y,d=s.y,f=o.y,p=Math.min(a,c,l),m=Math.min(h,d,f),E=Math.max(a,c,l),g=Math.max(h,d,f),_=Af(p,m,e,t,n),M=Af(E,g,e,t,n);let S=i.prevZ,b=i.nextZ;for(;S&&S.z>=_&&b&&b.z<=M;){if(S.x>=p&&S.x<=E&&S.y>=m&&S.y<=g&&S!==r&&S!==o&&aa(a,h,c,d,l,f,S.x,S.y)&&sn(S.prev,S,S.next)>=0||(S=S.prevZ,b.x>=p&&b.x<=E&&b.y>=m&&b.y<=g&&b!==r&&b!==o&&aa(a,h,c,d,l,f,b.x,b.y)&&sn(b.prev,b,b.next)>=0))return!1;b=b.nextZ}for(;S&&S.z>=_;){if(S.x>=p&&S.x<=E&&S.y>=m&&S.y<=g&&S!==r&&S!==o&&aa(a,h,c,d,l,f,S.x,S.y)&&sn(S.prev,S,S.next)>=0)return!1;S=S.prevZ}for(;b&&b.z<=M;){if(b.x>=p&&b.x<=E&&b.y>=m&&b.y<=g&&b!==r&&b!==o&&aa(a,h,c,d,l,f,b.x,b.y)&&sn(b.prev,b,b.next)>=0)return!1;b=b.nextZ}return!0}function mb(i,e){let t=i;do{const n=t.prev,r=t.next.next;!Ao(n,r)&&rv(n,t,t.next,r)&&La(n,r)&&La(r,n)&&(e.push(n.i,t.i,r.i),Da(t),Da(t.next),t=i=r),t=t.next}while(t!==i);return As(t)}function gb(i,e,t,n,r,s){let o=i;do{let a=o.next.next;for(;a!==o.prev;){if(o.i!==a.i&&wb(o,a)){let c=sv(o,a);o=As(o,o.next),c=As(c,c.next),Pa(o,e,t,n,r,s,0),Pa(c,e,t,n,r,s,0);return}a=a.next}o=o.next}while(o!==i)}function _b(i,e,t,n){const r=[];for(let s=0,o=e.length;s<o;s++){const a=e[s]*n,c=s<o-1?e[s+1]*n:i.length,l=nv(i,a,c,n,!1);l===l.next&&(l.steiner=!0),r.push(Eb(l))}r.sort(vb);for(let s=0;s<r.length;s++)t=xb(r[s],t);return t}function vb(i,e){let t=i.x-e.x;if(t===0&&(t=i.y-e.y,t===0)){const n=(i.next.y-i.y)/(i.next.x-i.x),r=(e.next.y-e.y)/(e.next.x-e.x);t=n-r}return t}function xb(i,e){const t=yb(i,e);if(!t)return e;const n=sv(t,i);return As(n,n.next),As(t,t.next)}function yb(i,e){let t=e;const n=i.x,r=i.y;let s=-1/0,o;if(Ao(i,t))return t;do{if(Ao(i,t.next))return t.next;if(r<=t.y&&r>=t.next.y&&t.next.y!==t.y){const d=t.x+(r-t.y)*(t.next.x-t.x)/(t.next.y-t.y);if(d<=n&&d>s&&(s=d,o=t.x<t.next.x?t:t.next,d===n))return o}t=t.next}while(t!==e);if(!o)return null;const a=o,c=o.x,l=o.y;let h=1/0;t=o;do{if(n>=t.x&&t.x>=c&&n!==t.x&&iv(r<l?n:s,r,c,l,r<l?s:n,r,t.x,t.y)){const d=Math.abs(r-t.y)/(n-t.x);La(t,i)&&(d<h||d===h&&(t.x>o.x||t.x===o.x&&Sb(o,t)))&&(o=t,h=d)}t=t.next}while(t!==a);return o}function Sb(i,e){return sn(i.prev,i,e.prev)<0&&sn(e.next,i,i.next)<0}function Mb(i,e,t,n){let r=i;do r.z===0&&(r.z=Af(r.x,r.y,e,t,n)),r.prevZ=r.prev,r.nextZ=r.next,r=r.next;while(r!==i);r.prevZ.nextZ=null,r.prevZ=null,bb(r)}function bb(i){let e,t=1;do{let n=i,r;i=null;let s=null;for(e=0;n;){e++;let o=n,a=0;for(let l=0;l<t&&(a++,o=o.nextZ,!!o);l++);let c=t;for(;a>0||c>0&&o;)a!==0&&(c===0||!o||n.z<=o.z)?(r=n,n=n.nextZ,a--):(r=o,o=o.nextZ,c--),s?s.nextZ=r:i=r,r.prevZ=s,s=r;n=o}s.nextZ=null,t*=2}while(e>1);return i}function Af(i,e,t,n,r){return i=(i-t)*r|0,e=(e-n)*r|0,i=(i|i<<8)&16711935,i=(i|i<<4)&252645135,i=(i|i<<2)&858993459,i=(i|i<<1)&1431655765,e=(e|e<<8)&16711935,e=(e|e<<4)&252645135,e=(e|e<<2)&858993459,e=(e|e<<1)&1431655765,i|e<<1}function Eb(i){let e=i,t=i;do(e.x<t.x||e.x===t.x&&e.y<t.y)&&(t=e),e=e.next;while(e!==i);return t}function iv(i,e,t,n,r,s,o,a){return(r-o)*(e-a)>=(i-o)*(s-a)&&(i-o)*(n-a)>=(t-o)*(e-a)&&(t-o)*(s-a)>=(r-o)*(n-a)}function aa(i,e,t,n,r,s,o,a){return!(i===o&&e===a)&&iv(i,e,t,n,r,s,o,a)}function wb(i,e){return i.next.i!==e.i&&i.prev.i!==e.i&&!Ab(i,e)&&(La(i,e)&&La(e,i)&&Tb(i,e)&&(sn(i.prev,i,e.prev)||sn(i,e.prev,e))||Ao(i,e)&&sn(i.prev,i,i.next)>0&&sn(e.prev,e,e.next)>0)}function sn(i,e,t){return(e.y-i.y)*(t.x-e.x)-(e.x-i.x)*(t.y-e.y)}function Ao(i,e){return i.x===e.x&&i.y===e.y}function rv(i,e,t,n){const r=Al(sn(i,e,t)),s=Al(sn(i,e,n)),o=Al(sn(t,n,i)),a=Al(sn(t,n,e));return!!(r!==s&&o!==a||r===0&&wl(i,t,e)||s===0&&wl(i,n,e)||o===0&&wl(t,i,n)||a===0&&wl(t,e,n))}function wl(i,e,t){return e.x<=Math.max(i.x,t.x)&&e.x>=Math.min(i.x,t.x)&&e.y<=Math.max(i.y,t.y)&&e.y>=Math.min(i.y,t.y)}function Al(i){return i>0?1:i<0?-1:0}function Ab(i,e){let t=i;do{if(t.i!==i.i&&t.next.i!==i.i&&t.i!==e.i&&t.next.i!==e.i&&rv(t,t.next,i,e))return!0;t=t.next}while(t!==i);return!1}function La(i,e){return sn(i.prev,i,i.next)<0?sn(i,e,i.next)>=0&&sn(i,i.prev,e)>=0:sn(i,e,i.prev)<0||sn(i,i.next,e)<0}function Tb(i,e){let t=i,n=!1;const r=(i.x+e.x)/2,s=(i.y+e.y)/2;do t.y>s!=t.next.y>s&&t.next.y!==t.y&&r<(t.next.x-t.x)*(s-t.y)/(t.next.y-t.y)+t.x&&(n=!n),t=t.next;while(t!==i);return n}function sv(i,e){const t=Tf(i.i,i.x,i.y),n=Tf(e.i,e.x,e.y),r=i.next,s=e.prev;return i.next=e,e.prev=i,t.next=r,r.prev=t,n.next=t,t.prev=n,s.next=n,n.prev=s,n}function Qm(i,e,t,n){const r=Tf(i,e,t);return n?(r.next=n.next,r.prev=n,n.next.prev=r,n.next=r):(r.prev=r,r.next=r),r}function Da(i){i.next.prev=i.prev,i.prev.next=i.next,i.prevZ&&(i.prevZ.nextZ=i.nextZ),i.nextZ&&(i.nextZ.prevZ=i.prevZ)}function Tf(i,e,t){return{i,x:e,y:t,prev:null,next:null,z:0,prevZ:null,nextZ:null,steiner:!1}}function Rb(i,e,t,n){let r=0;for(let s=e,o=t-n;s<t;s+=n)r+=(i[o]-i[s])*(i[s+1]+i[o+1]),o=s;return r}class Cb{static triangulate(e,t,n=2){return fb(e,t,n)}}class ya{static area(e){const t=e.length;let n=0;for(let r=t-1,s=0;s<t;r=s++)n+=e[r].x*e[s].y-e[s].x*e[r].y;return n*.5}static isClockWise(e){return ya.area(e)<0}static triangulateShape(e,t){const n=[],r=[],s=[];eg(e),tg(n,e);let o=e.length;t.forEach(eg);for(let c=0;c<t.length;c++)r.push(o),o+=t[c].length,tg(n,t[c]);const a=Cb.triangulate(n,r);for(let c=0;c<a.length;c+=3)s.push(a.slice(c,c+3));return s}}function eg(i){const e=i.length;e>2&&i[e-1].equals(i[0])&&i.pop()}function tg(i,e){for(let t=0;t<e.length;t++)i.push(e[t].x),i.push(e[t].y)}class ho extends pd{constructor(e=1,t=0){const n=[1,0,0,-1,0,0,0,1,0,0,-1,0,0,0,1,0,0,-1],r=[0,2,4,0,4,3,0,3,5,0,5,2,1,2,5,1,5,3,1,3,4,1,4,2];super(n,r,e,t),this.type="OctahedronGeometry",this.parameters={radius:e,detail:t}}static fromJSON(e){return new ho(e.radius,e.detail)}}class Ts extends Xt{constructor(e=1,t=1,n=1,r=1){super(),this.type="PlaneGeometry",this.parameters={width:e,height:t,widthSegments:n,heightSegments:r};const s=e/2,o=t/2,a=Math.floor(n),c=Math.floor(r),l=a+1,h=c+1,d=e/a,f=t/c,p=[],m=[],E=[],g=[];for(let _=0;_<h;_++){const M=_*f-o;for(let S=0;S<l;S++){const b=S*d-s;m.push(b,-M,0),E.push(0,0,1),g.push(S/a),g.push(1-_/c)}}for(let _=0;_<c;_++)for(let M=0;M<a;M++){const S=M+l*_,b=M+l*(_+1),C=M+1+l*(_+1),R=M+1+l*_;p.push(S,b,R),p.push(b,C,R)}this.setIndex(p),this.setAttribute("position",new gt(m,3)),this.setAttribute("normal",new gt(E,3)),this.setAttribute("uv",new gt(g,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new Ts(e.width,e.height,e.widthSegments,e.heightSegments)}}class _d extends Xt{constructor(e=new tv([new Ue(0,.5),new Ue(-.5,-.5),new Ue(.5,-.5)]),t=12){super(),this.type="ShapeGeometry",this.parameters={shapes:e,curveSegments:t};const n=[],r=[],s=[],o=[];let a=0,c=0;if(Array.isArray(e)===!1)l(e);else for(let h=0;h<e.length;h++)l(e[h]),this.addGroup(a,c,h),a+=c,c=0;this.setIndex(n),this.setAttribute("position",new gt(r,3)),this.setAttribute("normal",new gt(s,3)),this.setAttribute("uv",new gt(o,2));function l(h){const d=r.length/3,f=h.extractPoints(t);let p=f.shape;const m=f.holes;ya.isClockWise(p)===!1&&(p=p.reverse());for(let g=0,_=m.length;g<_;g++){const M=m[g];ya.isClockWise(M)===!0&&(m[g]=M.reverse())}const E=ya.triangulateShape(p,m);for(let g=0,_=m.length;g<_;g++){const M=m[g];p=p.concat(M)}for(let g=0,_=p.length;g<_;g++){const M=p[g];r.push(M.x,M.y,0),s.push(0,0,1),o.push(M.x,M.y)}for(let g=0,_=E.length;g<_;g++){const M=E[g],S=M[0]+d,b=M[1]+d,C=M[2]+d;n.push(S,b,C),c+=3}}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}toJSON(){const e=super.toJSON(),t=this.parameters.shapes;return Pb(t,e)}static fromJSON(e,t){const n=[];for(let r=0,s=e.shapes.length;r<s;r++){const o=t[e.shapes[r]];n.push(o)}return new _d(n,e.curveSegments)}}function Pb(i,e){if(e.shapes=[],Array.isArray(i))for(let t=0,n=i.length;t<n;t++){const r=i[t];e.shapes.push(r.uuid)}else e.shapes.push(i.uuid);return e}class Ia extends Xt{constructor(e=1,t=32,n=16,r=0,s=Math.PI*2,o=0,a=Math.PI){super(),this.type="SphereGeometry",this.parameters={radius:e,widthSegments:t,heightSegments:n,phiStart:r,phiLength:s,thetaStart:o,thetaLength:a},t=Math.max(3,Math.floor(t)),n=Math.max(2,Math.floor(n));const c=Math.min(o+a,Math.PI);let l=0;const h=[],d=new H,f=new H,p=[],m=[],E=[],g=[];for(let _=0;_<=n;_++){const M=[],S=_/n,b=o+S*a,C=e*Math.cos(b),R=Math.sqrt(e*e-C*C);let v=0;_===0&&o===0?v=.5/t:_===n&&c===Math.PI&&(v=-.5/t);for(let A=0;A<=t;A++){const B=A/t,D=r+B*s;d.x=-R*Math.cos(D),d.y=C,d.z=R*Math.sin(D),m.push(d.x,d.y,d.z),f.copy(d).normalize(),E.push(f.x,f.y,f.z),g.push(B+v,1-S),M.push(l++)}h.push(M)}for(let _=0;_<n;_++)for(let M=0;M<t;M++){const S=h[_][M+1],b=h[_][M],C=h[_+1][M],R=h[_+1][M+1];(_!==0||o>0)&&p.push(S,b,R),(_!==n-1||c<Math.PI)&&p.push(b,C,R)}this.setIndex(p),this.setAttribute("position",new gt(m,3)),this.setAttribute("normal",new gt(E,3)),this.setAttribute("uv",new gt(g,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new Ia(e.radius,e.widthSegments,e.heightSegments,e.phiStart,e.phiLength,e.thetaStart,e.thetaLength)}}class xs extends Xt{constructor(e=1,t=.4,n=12,r=48,s=Math.PI*2,o=0,a=Math.PI*2){super(),this.type="TorusGeometry",this.parameters={radius:e,tube:t,radialSegments:n,tubularSegments:r,arc:s,thetaStart:o,thetaLength:a},n=Math.floor(n),r=Math.floor(r);const c=[],l=[],h=[],d=[],f=new H,p=new H,m=new H;for(let E=0;E<=n;E++){const g=o+E/n*a;for(let _=0;_<=r;_++){const M=_/r*s;p.x=(e+t*Math.cos(g))*Math.cos(M),p.y=(e+t*Math.cos(g))*Math.sin(M),p.z=t*Math.sin(g),l.push(p.x,p.y,p.z),f.x=e*Math.cos(M),f.y=e*Math.sin(M),m.subVectors(p,f).normalize(),h.push(m.x,m.y,m.z),d.push(_/r),d.push(E/n)}}for(let E=1;E<=n;E++)for(let g=1;g<=r;g++){const _=(r+1)*E+g-1,M=(r+1)*(E-1)+g-1,S=(r+1)*(E-1)+g,b=(r+1)*E+g;c.push(_,M,b),c.push(M,S,b)}this.setIndex(c),this.setAttribute("position",new gt(l,3)),this.setAttribute("normal",new gt(h,3)),this.setAttribute("uv",new gt(d,2))}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}static fromJSON(e){return new xs(e.radius,e.tube,e.radialSegments,e.tubularSegments,e.arc,e.thetaStart,e.thetaLength)}}class Lb extends Xt{constructor(e=null){if(super(),this.type="WireframeGeometry",this.parameters={geometry:e},e!==null){const t=[],n=new Set,r=new H,s=new H;if(e.index!==null){const o=e.attributes.position,a=e.index;let c=e.groups;c.length===0&&(c=[{start:0,count:a.count,materialIndex:0}]);for(let l=0,h=c.length;l<h;++l){const d=c[l],f=d.start,p=d.count;for(let m=f,E=f+p;m<E;m+=3)for(let g=0;g<3;g++){const _=a.getX(m+g),M=a.getX(m+(g+1)%3);r.fromBufferAttribute(o,_),s.fromBufferAttribute(o,M),ng(r,s,n)===!0&&(t.push(r.x,r.y,r.z),t.push(s.x,s.y,s.z))}}}else{const o=e.attributes.position;for(let a=0,c=o.count/3;a<c;a++)for(let l=0;l<3;l++){const h=3*a+l,d=3*a+(l+1)%3;r.fromBufferAttribute(o,h),s.fromBufferAttribute(o,d),ng(r,s,n)===!0&&(t.push(r.x,r.y,r.z),t.push(s.x,s.y,s.z))}}this.setAttribute("position",new gt(t,3))}}copy(e){return super.copy(e),this.parameters=Object.assign({},e.parameters),this}}function ng(i,e,t){const n=`${i.x},${i.y},${i.z}-${e.x},${e.y},${e.z}`,r=`${e.x},${e.y},${e.z}-${i.x},${i.y},${i.z}`;return t.has(n)===!0||t.has(r)===!0?!1:(t.add(n),t.add(r),!0)}function To(i){const e={};for(const t in i){e[t]={};for(const n in i[t]){const r=i[t][n];if(ig(r))r.isRenderTargetTexture?(Qe("UniformsUtils: Textures of render targets cannot be cloned via cloneUniforms() or mergeUniforms()."),e[t][n]=null):e[t][n]=r.clone();else if(Array.isArray(r))if(ig(r[0])){const s=[];for(let o=0,a=r.length;o<a;o++)s[o]=r[o].clone();e[t][n]=s}else e[t][n]=r.slice();else e[t][n]=r}}return e}function ti(i){const e={};for(let t=0;t<i.length;t++){const n=To(i[t]);for(const r in n)e[r]=n[r]}return e}function ig(i){return i&&(i.isColor||i.isMatrix3||i.isMatrix4||i.isVector2||i.isVector3||i.isVector4||i.isTexture||i.isQuaternion)}function Db(i){const e=[];for(let t=0;t<i.length;t++)e.push(i[t].clone());return e}function ov(i){const e=i.getRenderTarget();return e===null?i.outputColorSpace:e.isXRRenderTarget===!0?e.texture.colorSpace:yt.workingColorSpace}const vd={clone:To,merge:ti};var Ib=`void main() {
	gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );
}`,Nb=`void main() {
	gl_FragColor = vec4( 1.0, 0.0, 0.0, 1.0 );
}`;class is extends Cs{constructor(e){super(),this.isShaderMaterial=!0,this.type="ShaderMaterial",this.defines={},this.uniforms={},this.uniformsGroups=[],this.vertexShader=Ib,this.fragmentShader=Nb,this.linewidth=1,this.wireframe=!1,this.wireframeLinewidth=1,this.fog=!1,this.lights=!1,this.clipping=!1,this.forceSinglePass=!0,this.extensions={clipCullDistance:!1,multiDraw:!1},this.defaultAttributeValues={color:[1,1,1],uv:[0,0],uv1:[0,0]},this.index0AttributeName=void 0,this.uniformsNeedUpdate=!1,this.glslVersion=null,e!==void 0&&this.setValues(e)}copy(e){return super.copy(e),this.fragmentShader=e.fragmentShader,this.vertexShader=e.vertexShader,this.uniforms=To(e.uniforms),this.uniformsGroups=Db(e.uniformsGroups),this.defines=Object.assign({},e.defines),this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.fog=e.fog,this.lights=e.lights,this.clipping=e.clipping,this.extensions=Object.assign({},e.extensions),this.glslVersion=e.glslVersion,this.defaultAttributeValues=Object.assign({},e.defaultAttributeValues),this.index0AttributeName=e.index0AttributeName,this.uniformsNeedUpdate=e.uniformsNeedUpdate,this}toJSON(e){const t=super.toJSON(e);t.glslVersion=this.glslVersion,t.uniforms={};for(const r in this.uniforms){const o=this.uniforms[r].value;o&&o.isTexture?t.uniforms[r]={type:"t",value:o.toJSON(e).uuid}:o&&o.isColor?t.uniforms[r]={type:"c",value:o.getHex()}:o&&o.isVector2?t.uniforms[r]={type:"v2",value:o.toArray()}:o&&o.isVector3?t.uniforms[r]={type:"v3",value:o.toArray()}:o&&o.isVector4?t.uniforms[r]={type:"v4",value:o.toArray()}:o&&o.isMatrix3?t.uniforms[r]={type:"m3",value:o.toArray()}:o&&o.isMatrix4?t.uniforms[r]={type:"m4",value:o.toArray()}:t.uniforms[r]={value:o}}Object.keys(this.defines).length>0&&(t.defines=this.defines),t.vertexShader=this.vertexShader,t.fragmentShader=this.fragmentShader,t.lights=this.lights,t.clipping=this.clipping;const n={};for(const r in this.extensions)this.extensions[r]===!0&&(n[r]=!0);return Object.keys(n).length>0&&(t.extensions=n),t}fromJSON(e,t){if(super.fromJSON(e,t),e.uniforms!==void 0)for(const n in e.uniforms){const r=e.uniforms[n];switch(this.uniforms[n]={},r.type){case"t":this.uniforms[n].value=t[r.value]||null;break;case"c":this.uniforms[n].value=new ft().setHex(r.value);break;case"v2":this.uniforms[n].value=new Ue().fromArray(r.value);break;case"v3":this.uniforms[n].value=new H().fromArray(r.value);break;case"v4":this.uniforms[n].value=new Wt().fromArray(r.value);break;case"m3":this.uniforms[n].value=new at().fromArray(r.value);break;case"m4":this.uniforms[n].value=new St().fromArray(r.value);break;default:this.uniforms[n].value=r.value}}if(e.defines!==void 0&&(this.defines=e.defines),e.vertexShader!==void 0&&(this.vertexShader=e.vertexShader),e.fragmentShader!==void 0&&(this.fragmentShader=e.fragmentShader),e.glslVersion!==void 0&&(this.glslVersion=e.glslVersion),e.extensions!==void 0)for(const n in e.extensions)this.extensions[n]=e.extensions[n];return e.lights!==void 0&&(this.lights=e.lights),e.clipping!==void 0&&(this.clipping=e.clipping),this}}class Ub extends is{constructor(e){super(e),this.isRawShaderMaterial=!0,this.type="RawShaderMaterial"}}class eo extends Cs{constructor(e){super(),this.isMeshLambertMaterial=!0,this.type="MeshLambertMaterial",this.color=new ft(16777215),this.map=null,this.lightMap=null,this.lightMapIntensity=1,this.aoMap=null,this.aoMapIntensity=1,this.emissive=new ft(0),this.emissiveIntensity=1,this.emissiveMap=null,this.bumpMap=null,this.bumpScale=1,this.normalMap=null,this.normalMapType=Ef,this.normalScale=new Ue(1,1),this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.specularMap=null,this.alphaMap=null,this.envMap=null,this.envMapRotation=new Pr,this.combine=Qf,this.reflectivity=1,this.envMapIntensity=1,this.refractionRatio=.98,this.wireframe=!1,this.wireframeLinewidth=1,this.wireframeLinecap="round",this.wireframeLinejoin="round",this.flatShading=!1,this.fog=!0,this.setValues(e)}copy(e){return super.copy(e),this.color.copy(e.color),this.map=e.map,this.lightMap=e.lightMap,this.lightMapIntensity=e.lightMapIntensity,this.aoMap=e.aoMap,this.aoMapIntensity=e.aoMapIntensity,this.emissive.copy(e.emissive),this.emissiveMap=e.emissiveMap,this.emissiveIntensity=e.emissiveIntensity,this.bumpMap=e.bumpMap,this.bumpScale=e.bumpScale,this.normalMap=e.normalMap,this.normalMapType=e.normalMapType,this.normalScale.copy(e.normalScale),this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this.specularMap=e.specularMap,this.alphaMap=e.alphaMap,this.envMap=e.envMap,this.envMapRotation.copy(e.envMapRotation),this.combine=e.combine,this.reflectivity=e.reflectivity,this.envMapIntensity=e.envMapIntensity,this.refractionRatio=e.refractionRatio,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this.wireframeLinecap=e.wireframeLinecap,this.wireframeLinejoin=e.wireframeLinejoin,this.flatShading=e.flatShading,this.fog=e.fog,this}}class Ob extends Cs{constructor(e){super(),this.isMeshDepthMaterial=!0,this.type="MeshDepthMaterial",this.depthPacking=eM,this.map=null,this.alphaMap=null,this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.wireframe=!1,this.wireframeLinewidth=1,this.setValues(e)}copy(e){return super.copy(e),this.depthPacking=e.depthPacking,this.map=e.map,this.alphaMap=e.alphaMap,this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this.wireframe=e.wireframe,this.wireframeLinewidth=e.wireframeLinewidth,this}}class Fb extends Cs{constructor(e){super(),this.isMeshDistanceMaterial=!0,this.type="MeshDistanceMaterial",this.map=null,this.alphaMap=null,this.displacementMap=null,this.displacementScale=1,this.displacementBias=0,this.setValues(e)}copy(e){return super.copy(e),this.map=e.map,this.alphaMap=e.alphaMap,this.displacementMap=e.displacementMap,this.displacementScale=e.displacementScale,this.displacementBias=e.displacementBias,this}}class av extends on{static registerNode(e){this.prototype._lightNode=e}constructor(e,t=1){super(),this.isLight=!0,this.type="Light",this.color=new ft(e),this.intensity=t}copy(e,t){return super.copy(e,t),this.color.copy(e.color),this.intensity=e.intensity,this}toJSON(e){const t=super.toJSON(e);return t.object.color=this.color.getHex(),t.object.intensity=this.intensity,t}}class kb extends av{constructor(e,t,n){super(e,n),this.isHemisphereLight=!0,this.type="HemisphereLight",this.position.copy(on.DEFAULT_UP),this.updateMatrix(),this.groundColor=new ft(t)}copy(e,t){return super.copy(e,t),this.groundColor.copy(e.groundColor),this}toJSON(e){const t=super.toJSON(e);return t.object.groundColor=this.groundColor.getHex(),t}}const oh=new St,rg=new H,sg=new H;class Bb{constructor(e){this.camera=e,this.intensity=1,this.bias=0,this.biasNode=null,this.normalBias=0,this.radius=1,this.blurSamples=8,this.mapSize=new Ue(512,512),this.mapType=xi,this.map=null,this.mapPass=null,this.matrix=new St,this.autoUpdate=!0,this.needsUpdate=!1,this._frustum=new Ca,this._frameExtents=new Ue(1,1),this._viewportCount=1,this._viewports=[new Wt(0,0,1,1)]}getViewportCount(){return this._viewportCount}getCamera(){return this.camera}getFrustum(){return this._frustum}updateMatrices(e){const t=this.camera;rg.setFromMatrixPosition(e.matrixWorld),t.position.copy(rg),sg.setFromMatrixPosition(e.target.matrixWorld),t.lookAt(sg),t.updateMatrixWorld(),this._updateMatrix(t,this.matrix,this._frustum)}_updateMatrix(e,t,n,r){oh.multiplyMatrices(e.projectionMatrix,e.matrixWorldInverse),n.setFromProjectionMatrix(oh,e.coordinateSystem,e.reversedDepth);const s=this._frameExtents,o=r?r.z/s.x:1,a=r?r.w/s.y:1,c=r?r.x/s.x:0,l=r?r.y/s.y:0;e.coordinateSystem===Ta||e.reversedDepth?t.set(.5*o,0,0,.5*o+c,0,.5*a,0,.5*a+l,0,0,1,0,0,0,0,1):t.set(.5*o,0,0,.5*o+c,0,.5*a,0,.5*a+l,0,0,.5,.5,0,0,0,1),t.multiply(oh)}getViewport(e){return this._viewports[e]}getFrameExtents(){return this._frameExtents}dispose(){this.map&&this.map.dispose(),this.mapPass&&this.mapPass.dispose()}copy(e){return this.camera=e.camera.clone(),this.intensity=e.intensity,this.bias=e.bias,this.radius=e.radius,this.autoUpdate=e.autoUpdate,this.needsUpdate=e.needsUpdate,this.normalBias=e.normalBias,this.blurSamples=e.blurSamples,this.mapSize.copy(e.mapSize),this.mapType=e.mapType,this.biasNode=e.biasNode,this}clone(){return new this.constructor().copy(this)}toJSON(){const e={};return e.intensity=this.intensity,e.bias=this.bias,e.normalBias=this.normalBias,e.radius=this.radius,e.blurSamples=this.blurSamples,e.mapSize=this.mapSize.toArray(),e.mapType=this.mapType,e.camera=this.camera.toJSON(!1).object,delete e.camera.matrix,e}}const Tl=new H,Rl=new Fn,Qi=new H;class lv extends on{constructor(){super(),this.isCamera=!0,this.type="Camera",this.matrixWorldInverse=new St,this.projectionMatrix=new St,this.projectionMatrixInverse=new St,this.coordinateSystem=Wi,this._reversedDepth=!1}get reversedDepth(){return this._reversedDepth}copy(e,t){return super.copy(e,t),this.matrixWorldInverse.copy(e.matrixWorldInverse),this.projectionMatrix.copy(e.projectionMatrix),this.projectionMatrixInverse.copy(e.projectionMatrixInverse),this.coordinateSystem=e.coordinateSystem,this}getWorldDirection(e){return super.getWorldDirection(e).negate()}updateMatrixWorld(e){super.updateMatrixWorld(e),this.matrixWorld.decompose(Tl,Rl,Qi),Qi.x===1&&Qi.y===1&&Qi.z===1?this.matrixWorldInverse.copy(this.matrixWorld).invert():this.matrixWorldInverse.compose(Tl,Rl,Qi.set(1,1,1)).invert()}updateWorldMatrix(e,t,n=!1){super.updateWorldMatrix(e,t,n),this.matrixWorld.decompose(Tl,Rl,Qi),Qi.x===1&&Qi.y===1&&Qi.z===1?this.matrixWorldInverse.copy(this.matrixWorld).invert():this.matrixWorldInverse.compose(Tl,Rl,Qi.set(1,1,1)).invert()}clone(){return new this.constructor().copy(this)}}const Xr=new H,og=new Ue,ag=new Ue;class Hi extends lv{constructor(e=50,t=1,n=.1,r=2e3){super(),this.isPerspectiveCamera=!0,this.type="PerspectiveCamera",this.fov=e,this.zoom=1,this.near=n,this.far=r,this.focus=10,this.aspect=t,this.view=null,this.filmGauge=35,this.filmOffset=0,this.updateProjectionMatrix()}copy(e,t){return super.copy(e,t),this.fov=e.fov,this.zoom=e.zoom,this.near=e.near,this.far=e.far,this.focus=e.focus,this.aspect=e.aspect,this.view=e.view===null?null:Object.assign({},e.view),this.filmGauge=e.filmGauge,this.filmOffset=e.filmOffset,this}setFocalLength(e){const t=.5*this.getFilmHeight()/e;this.fov=Ra*2*Math.atan(t),this.updateProjectionMatrix()}getFocalLength(){const e=Math.tan(_o*.5*this.fov);return .5*this.getFilmHeight()/e}getEffectiveFOV(){return Ra*2*Math.atan(Math.tan(_o*.5*this.fov)/this.zoom)}getFilmWidth(){return this.filmGauge*Math.min(this.aspect,1)}getFilmHeight(){return this.filmGauge/Math.max(this.aspect,1)}getViewBounds(e,t,n){Xr.set(-1,-1,.5).applyMatrix4(this.projectionMatrixInverse),t.set(Xr.x,Xr.y).multiplyScalar(-e/Xr.z),Xr.set(1,1,.5).applyMatrix4(this.projectionMatrixInverse),n.set(Xr.x,Xr.y).multiplyScalar(-e/Xr.z)}getViewSize(e,t){return this.getViewBounds(e,og,ag),t.subVectors(ag,og)}setViewOffset(e,t,n,r,s,o){this.aspect=e/t,this.view===null&&(this.view={enabled:!0,fullWidth:1,fullHeight:1,offsetX:0,offsetY:0,width:1,height:1}),this.view.enabled=!0,this.view.fullWidth=e,this.view.fullHeight=t,this.view.offsetX=n,this.view.offsetY=r,this.view.width=s,this.view.height=o,this.updateProjectionMatrix()}clearViewOffset(){this.view!==null&&(this.view.enabled=!1),this.updateProjectionMatrix()}updateProjectionMatrix(){const e=this.near;let t=e*Math.tan(_o*.5*this.fov)/this.zoom,n=2*t,r=this.aspect*n,s=-.5*r;const o=this.view;if(this.view!==null&&this.view.enabled){const c=o.fullWidth,l=o.fullHeight;s+=o.offsetX*r/c,t-=o.offsetY*n/l,r*=o.width/c,n*=o.height/l}const a=this.filmOffset;a!==0&&(s+=e*a/this.getFilmWidth()),this.projectionMatrix.makePerspective(s,s+r,t,t-n,e,this.far,this.coordinateSystem,this.reversedDepth),this.projectionMatrixInverse.copy(this.projectionMatrix).invert()}toJSON(e){const t=super.toJSON(e);return t.object.fov=this.fov,t.object.zoom=this.zoom,t.object.near=this.near,t.object.far=this.far,t.object.focus=this.focus,t.object.aspect=this.aspect,this.view!==null&&(t.object.view=Object.assign({},this.view)),t.object.filmGauge=this.filmGauge,t.object.filmOffset=this.filmOffset,t}}class cv extends lv{constructor(e=-1,t=1,n=1,r=-1,s=.1,o=2e3){super(),this.isOrthographicCamera=!0,this.type="OrthographicCamera",this.zoom=1,this.view=null,this.left=e,this.right=t,this.top=n,this.bottom=r,this.near=s,this.far=o,this.updateProjectionMatrix()}copy(e,t){return super.copy(e,t),this.left=e.left,this.right=e.right,this.top=e.top,this.bottom=e.bottom,this.near=e.near,this.far=e.far,this.zoom=e.zoom,this.view=e.view===null?null:Object.assign({},e.view),this}setViewOffset(e,t,n,r,s,o){this.view===null&&(this.view={enabled:!0,fullWidth:1,fullHeight:1,offsetX:0,offsetY:0,width:1,height:1}),this.view.enabled=!0,this.view.fullWidth=e,this.view.fullHeight=t,this.view.offsetX=n,this.view.offsetY=r,this.view.width=s,this.view.height=o,this.updateProjectionMatrix()}clearViewOffset(){this.view!==null&&(this.view.enabled=!1),this.updateProjectionMatrix()}updateProjectionMatrix(){const e=(this.right-this.left)/(2*this.zoom),t=(this.top-this.bottom)/(2*this.zoom),n=(this.right+this.left)/2,r=(this.top+this.bottom)/2;let s=n-e,o=n+e,a=r+t,c=r-t;if(this.view!==null&&this.view.enabled){const l=(this.right-this.left)/this.view.fullWidth/this.zoom,h=(this.top-this.bottom)/this.view.fullHeight/this.zoom;s+=l*this.view.offsetX,o=s+l*this.view.width,a-=h*this.view.offsetY,c=a-h*this.view.height}this.projectionMatrix.makeOrthographic(s,o,a,c,this.near,this.far,this.coordinateSystem,this.reversedDepth),this.projectionMatrixInverse.copy(this.projectionMatrix).invert()}toJSON(e){const t=super.toJSON(e);return t.object.zoom=this.zoom,t.object.left=this.left,t.object.right=this.right,t.object.top=this.top,t.object.bottom=this.bottom,t.object.near=this.near,t.object.far=this.far,this.view!==null&&(t.object.view=Object.assign({},this.view)),t}}class zb extends Bb{constructor(){super(new cv(-5,5,5,-5,.5,500)),this.isDirectionalLightShadow=!0}}class Hb extends av{constructor(e,t){super(e,t),this.isDirectionalLight=!0,this.type="DirectionalLight",this.position.copy(on.DEFAULT_UP),this.updateMatrix(),this.target=new on,this.shadow=new zb}dispose(){super.dispose(),this.shadow.dispose()}copy(e){return super.copy(e),this.target=e.target.clone(),this.shadow=e.shadow.clone(),this}toJSON(e){const t=super.toJSON(e);return t.object.shadow=this.shadow.toJSON(),t.object.target=this.target.uuid,t}}class Gb extends Xt{constructor(){super(),this.isInstancedBufferGeometry=!0,this.type="InstancedBufferGeometry",this.instanceCount=1/0}copy(e){return super.copy(e),this.instanceCount=e.instanceCount,this}toJSON(){const e=super.toJSON();return e.instanceCount=this.instanceCount,e.isInstancedBufferGeometry=!0,e}}const to=-90,no=1;class Rf extends on{constructor(e,t,n){super(),this.type="CubeCamera",this.renderTarget=n,this.coordinateSystem=null,this.activeMipmapLevel=0;const r=new Hi(to,no,e,t);r.layers=this.layers,this.add(r);const s=new Hi(to,no,e,t);s.layers=this.layers,this.add(s);const o=new Hi(to,no,e,t);o.layers=this.layers,this.add(o);const a=new Hi(to,no,e,t);a.layers=this.layers,this.add(a);const c=new Hi(to,no,e,t);c.layers=this.layers,this.add(c);const l=new Hi(to,no,e,t);l.layers=this.layers,this.add(l)}updateCoordinateSystem(){const e=this.coordinateSystem,t=this.children.concat(),[n,r,s,o,a,c]=t;for(const l of t)this.remove(l);if(e===Wi)n.up.set(0,1,0),n.lookAt(1,0,0),r.up.set(0,1,0),r.lookAt(-1,0,0),s.up.set(0,0,-1),s.lookAt(0,1,0),o.up.set(0,0,1),o.lookAt(0,-1,0),a.up.set(0,1,0),a.lookAt(0,0,1),c.up.set(0,1,0),c.lookAt(0,0,-1);else if(e===Ta)n.up.set(0,-1,0),n.lookAt(-1,0,0),r.up.set(0,-1,0),r.lookAt(1,0,0),s.up.set(0,0,1),s.lookAt(0,1,0),o.up.set(0,0,-1),o.lookAt(0,-1,0),a.up.set(0,-1,0),a.lookAt(0,0,1),c.up.set(0,-1,0),c.lookAt(0,0,-1);else throw new Error("THREE.CubeCamera.updateCoordinateSystem(): Invalid coordinate system: "+e);for(const l of t)this.add(l),l.updateMatrixWorld()}update(e,t){this.parent===null&&this.updateMatrixWorld();const{renderTarget:n,activeMipmapLevel:r}=this;this.coordinateSystem!==e.coordinateSystem&&(this.coordinateSystem=e.coordinateSystem,this.updateCoordinateSystem());const[s,o,a,c,l,h]=this.children,d=e.getRenderTarget(),f=e.getActiveCubeFace(),p=e.getActiveMipmapLevel(),m=e.xr.enabled;e.xr.enabled=!1;const E=n.texture.mipmapsAutoUpdate;n.texture.mipmapsAutoUpdate=!1;let g=!1;e.isWebGLRenderer===!0?g=e.state.buffers.depth.getReversed():g=e.reversedDepthBuffer,e.setRenderTarget(n,0,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,s),e.setRenderTarget(n,1,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,o),e.setRenderTarget(n,2,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,a),e.setRenderTarget(n,3,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,c),e.setRenderTarget(n,4,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,l),n.texture.mipmapsAutoUpdate=E,e.setRenderTarget(n,5,r),g&&e.autoClear===!1&&e.clearDepth(),e.render(t,h),e.setRenderTarget(d,f,p),e.xr.enabled=m,n.texture.needsPMREMUpdate=!0}}class Vb extends Hi{constructor(e=[]){super(),this.isArrayCamera=!0,this.isMultiViewCamera=!1,this.cameras=e,this.perCameraFrustumCulled=!1}}class Cf extends WM{constructor(e,t,n=1){super(e,t),this.isInstancedInterleavedBuffer=!0,this.meshPerAttribute=n}copy(e){return super.copy(e),this.meshPerAttribute=e.meshPerAttribute,this}clone(e){const t=super.clone(e);return t.meshPerAttribute=this.meshPerAttribute,t}toJSON(e){const t=super.toJSON(e);return t.isInstancedInterleavedBuffer=!0,t.meshPerAttribute=this.meshPerAttribute,t}}const lg=new St;class Wb{constructor(e,t,n=0,r=1/0){this.ray=new Oa(e,t),this.near=n,this.far=r,this.camera=null,this.layers=new hd,this.params={Mesh:{},Line:{threshold:1},LOD:{},Points:{threshold:1},Sprite:{}}}set(e,t){this.ray.set(e,t)}setFromCamera(e,t){t.isPerspectiveCamera?(this.ray.origin.setFromMatrixPosition(t.matrixWorld),this.ray.direction.set(e.x,e.y,.5).unproject(t).sub(this.ray.origin).normalize(),this.camera=t):t.isOrthographicCamera?(this.ray.origin.set(e.x,e.y,t.projectionMatrix.elements[14]).unproject(t),this.ray.direction.set(0,0,-1).transformDirection(t.matrixWorld),this.camera=t):wt("Raycaster: Unsupported camera type: "+t.type)}setFromXRController(e){return lg.identity().extractRotation(e.matrixWorld),this.ray.origin.setFromMatrixPosition(e.matrixWorld),this.ray.direction.set(0,0,-1).applyMatrix4(lg),this}intersectObject(e,t=!0,n=[]){return Pf(e,this,n,t),n.sort(cg),n}intersectObjects(e,t=!0,n=[]){for(let r=0,s=e.length;r<s;r++)Pf(e[r],this,n,t);return n.sort(cg),n}}function cg(i,e){return i.distance-e.distance}function Pf(i,e,t,n){let r=!0;if(i.layers.test(e.layers)&&i.raycast(e,t)===!1&&(r=!1),r===!0&&n===!0){const s=i.children;for(let o=0,a=s.length;o<a;o++)Pf(s[o],e,t,!0)}}class ug{constructor(e=1,t=0,n=0){this.radius=e,this.phi=t,this.theta=n}set(e,t,n){return this.radius=e,this.phi=t,this.theta=n,this}copy(e){return this.radius=e.radius,this.phi=e.phi,this.theta=e.theta,this}makeSafe(){return this.phi=st(this.phi,1e-6,Math.PI-1e-6),this}setFromVector3(e){return this.setFromCartesianCoords(e.x,e.y,e.z)}setFromCartesianCoords(e,t,n){return this.radius=Math.sqrt(e*e+t*t+n*n),this.radius===0?(this.theta=0,this.phi=0):(this.theta=Math.atan2(e,n),this.phi=Math.acos(st(t/this.radius,-1,1))),this}clone(){return new this.constructor().copy(this)}}const hg=new H,Cl=new H,io=new H,ro=new H,ah=new H,Xb=new H,Yb=new H;class qb{constructor(e=new H,t=new H){this.start=e,this.end=t}set(e,t){return this.start.copy(e),this.end.copy(t),this}copy(e){return this.start.copy(e.start),this.end.copy(e.end),this}getCenter(e){return e.addVectors(this.start,this.end).multiplyScalar(.5)}delta(e){return e.subVectors(this.end,this.start)}distanceSq(){return this.start.distanceToSquared(this.end)}distance(){return this.start.distanceTo(this.end)}at(e,t){return this.delta(t).multiplyScalar(e).add(this.start)}closestPointToPointParameter(e,t){hg.subVectors(e,this.start),Cl.subVectors(this.end,this.start);const n=Cl.dot(Cl);if(n===0)return 0;let s=Cl.dot(hg)/n;return t&&(s=st(s,0,1)),s}closestPointToPoint(e,t,n){const r=this.closestPointToPointParameter(e,t);return this.delta(n).multiplyScalar(r).add(this.start)}distanceSqToLine3(e,t=Xb,n=Yb){const r=10000000000000001e-32;let s,o;const a=this.start,c=e.start,l=this.end,h=e.end;io.subVectors(l,a),ro.subVectors(h,c),ah.subVectors(a,c);const d=io.dot(io),f=ro.dot(ro),p=ro.dot(ah);if(d<=r&&f<=r)return t.copy(a),n.copy(c),t.distanceToSquared(n);if(d<=r)s=0,o=p/f,o=st(o,0,1);else{const m=io.dot(ah);if(f<=r)o=0,s=st(-m/d,0,1);else{const E=io.dot(ro),g=d*f-E*E;g!==0?s=st((E*p-m*f)/g,0,1):s=0,o=(E*s+p)/f,o<0?(o=0,s=st(-m/d,0,1)):o>1&&(o=1,s=st((E-m)/d,0,1))}}return t.copy(a).addScaledVector(io,s),n.copy(c).addScaledVector(ro,o),t.distanceToSquared(n)}applyMatrix4(e){return this.start.applyMatrix4(e),this.end.applyMatrix4(e),this}equals(e){return e.start.equals(this.start)&&e.end.equals(this.end)}clone(){return new this.constructor().copy(this)}}class $b extends _a{constructor(e=10,t=10,n=4473924,r=8947848){n=new ft(n),r=new ft(r);const s=t/2,o=e/t,a=e/2,c=[],l=[];for(let f=0,p=0,m=-a;f<=t;f++,m+=o){c.push(-a,0,m,a,0,m),c.push(m,0,-a,m,0,a);const E=f===s?n:r;E.toArray(l,p),p+=3,E.toArray(l,p),p+=3,E.toArray(l,p),p+=3,E.toArray(l,p),p+=3}const h=new Xt;h.setAttribute("position",new gt(c,3)),h.setAttribute("color",new gt(l,3));const d=new rr({vertexColors:!0,toneMapped:!1});super(h,d),this.type="GridHelper"}dispose(){super.dispose(),this.geometry.dispose(),this.material.dispose()}}const fg=new H;let Pl,lh;class Zb extends on{constructor(e=new H(0,0,1),t=new H(0,0,0),n=1,r=16776960,s=n*.2,o=s*.2){super(),this.type="ArrowHelper",Pl===void 0&&(Pl=new Xt,Pl.setAttribute("position",new gt([0,0,0,0,1,0],3)),lh=new dd(.5,1,5,1),lh.translate(0,-.5,0)),this.position.copy(t),this.line=new Ai(Pl,new rr({color:r,toneMapped:!1})),this.line.matrixAutoUpdate=!1,this.add(this.line),this.cone=new Ne(lh,new Fa({color:r,toneMapped:!1})),this.cone.matrixAutoUpdate=!1,this.add(this.cone),this.setDirection(e),this.setLength(n,s,o)}setDirection(e){if(e.y>.99999)this.quaternion.set(0,0,0,1);else if(e.y<-.99999)this.quaternion.set(1,0,0,0);else{fg.set(e.z,0,-e.x).normalize();const t=Math.acos(e.y);this.quaternion.setFromAxisAngle(fg,t)}}setLength(e,t=e*.2,n=t*.2){this.line.scale.set(1,Math.max(1e-4,e-t),1),this.line.updateMatrix(),this.cone.scale.set(n,t,n),this.cone.position.y=e,this.cone.updateMatrix()}setColor(e){this.line.material.color.set(e),this.cone.material.color.set(e)}copy(e){return super.copy(e,!1),this.line.copy(e.line),this.cone.copy(e.cone),this}dispose(){super.dispose(),this.line.geometry.dispose(),this.line.material.dispose(),this.cone.geometry.dispose(),this.cone.material.dispose()}}class Kb extends _a{constructor(e=1){const t=[0,0,0,e,0,0,0,0,0,0,e,0,0,0,0,0,0,e],n=[1,0,0,1,.6,0,0,1,0,.6,1,0,0,0,1,0,.6,1],r=new Xt;r.setAttribute("position",new gt(t,3)),r.setAttribute("color",new gt(n,3));const s=new rr({vertexColors:!0,toneMapped:!1});super(r,s),this.type="AxesHelper"}setColors(e,t,n){const r=new ft,s=this.geometry.attributes.color.array;return r.set(e),r.toArray(s,0),r.toArray(s,3),r.set(t),r.toArray(s,6),r.toArray(s,9),r.set(n),r.toArray(s,12),r.toArray(s,15),this.geometry.attributes.color.needsUpdate=!0,this}dispose(){super.dispose(),this.geometry.dispose(),this.material.dispose()}}class uv extends rs{constructor(e,t=null){super(),this.object=e,this.domElement=t,this.enabled=!0,this.state=-1,this.keys={},this.mouseButtons={LEFT:null,MIDDLE:null,RIGHT:null},this.touches={ONE:null,TWO:null}}connect(e){this.domElement!==null&&this.disconnect(),this.domElement=e}disconnect(){}dispose(){}update(){}}function dg(i,e,t,n){const r=Jb(n);switch(t){case I_:return i*e;case id:return i*e/r.components*r.byteLength;case rd:return i*e/r.components*r.byteLength;case ws:return i*e*2/r.components*r.byteLength;case sd:return i*e*2/r.components*r.byteLength;case N_:return i*e*3/r.components*r.byteLength;case or:return i*e*4/r.components*r.byteLength;case od:return i*e*4/r.components*r.byteLength;case ql:case $l:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*8;case Zl:case Kl:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case $h:case Kh:return Math.max(i,16)*Math.max(e,8)/4;case qh:case Zh:return Math.max(i,8)*Math.max(e,8)/2;case Jh:case jh:case ef:case tf:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*8;case Qh:case fc:case nf:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case rf:return Math.floor((i+3)/4)*Math.floor((e+3)/4)*16;case sf:return Math.floor((i+4)/5)*Math.floor((e+3)/4)*16;case of:return Math.floor((i+4)/5)*Math.floor((e+4)/5)*16;case af:return Math.floor((i+5)/6)*Math.floor((e+4)/5)*16;case lf:return Math.floor((i+5)/6)*Math.floor((e+5)/6)*16;case cf:return Math.floor((i+7)/8)*Math.floor((e+4)/5)*16;case uf:return Math.floor((i+7)/8)*Math.floor((e+5)/6)*16;case hf:return Math.floor((i+7)/8)*Math.floor((e+7)/8)*16;case ff:return Math.floor((i+9)/10)*Math.floor((e+4)/5)*16;case df:return Math.floor((i+9)/10)*Math.floor((e+5)/6)*16;case pf:return Math.floor((i+9)/10)*Math.floor((e+7)/8)*16;case mf:return Math.floor((i+9)/10)*Math.floor((e+9)/10)*16;case gf:return Math.floor((i+11)/12)*Math.floor((e+9)/10)*16;case _f:return Math.floor((i+11)/12)*Math.floor((e+11)/12)*16;case vf:case xf:case yf:return Math.ceil(i/4)*Math.ceil(e/4)*16;case Sf:case Mf:return Math.ceil(i/4)*Math.ceil(e/4)*8;case dc:case bf:return Math.ceil(i/4)*Math.ceil(e/4)*16}throw new Error(`Unable to determine texture byte length for ${t} format.`)}function Jb(i){switch(i){case xi:case C_:return{byteLength:1,components:1};case Aa:case P_:case ur:return{byteLength:2,components:1};case td:case nd:return{byteLength:2,components:4};case cr:case ed:case Vi:return{byteLength:4,components:1};case L_:case D_:return{byteLength:4,components:3}}throw new Error(`THREE.TextureUtils: Unknown texture type ${i}.`)}typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("register",{detail:{revision:jf}}));typeof window<"u"&&(window.__THREE__?Qe("WARNING: Multiple instances of Three.js being imported."):window.__THREE__=jf);function hv(){let i=null,e=!1,t=null,n=null;function r(s,o){n=i.requestAnimationFrame(r),t(s,o)}return{start:function(){e!==!0&&t!==null&&i!==null&&(n=i.requestAnimationFrame(r),e=!0)},stop:function(){i!==null&&i.cancelAnimationFrame(n),e=!1},setAnimationLoop:function(s){t=s},setContext:function(s){i=s}}}function jb(i){const e=new WeakMap;function t(a,c){const l=a.array,h=a.usage,d=l.byteLength,f=i.createBuffer();i.bindBuffer(c,f),i.bufferData(c,l,h),a.onUploadCallback();let p;if(l instanceof Float32Array)p=i.FLOAT;else if(typeof Float16Array<"u"&&l instanceof Float16Array)p=i.HALF_FLOAT;else if(l instanceof Uint16Array)a.isFloat16BufferAttribute?p=i.HALF_FLOAT:p=i.UNSIGNED_SHORT;else if(l instanceof Int16Array)p=i.SHORT;else if(l instanceof Uint32Array)p=i.UNSIGNED_INT;else if(l instanceof Int32Array)p=i.INT;else if(l instanceof Int8Array)p=i.BYTE;else if(l instanceof Uint8Array)p=i.UNSIGNED_BYTE;else if(l instanceof Uint8ClampedArray)p=i.UNSIGNED_BYTE;else throw new Error("THREE.WebGLAttributes: Unsupported buffer data format: "+l);return{buffer:f,type:p,bytesPerElement:l.BYTES_PER_ELEMENT,version:a.version,size:d}}function n(a,c,l){const h=c.array,d=c.updateRanges;if(i.bindBuffer(l,a),d.length===0)i.bufferSubData(l,0,h);else{d.sort((p,m)=>p.start-m.start);let f=0;for(let p=1;p<d.length;p++){const m=d[f],E=d[p];E.start<=m.start+m.count+1?m.count=Math.max(m.count,E.start+E.count-m.start):(++f,d[f]=E)}d.length=f+1;for(let p=0,m=d.length;p<m;p++){const E=d[p];i.bufferSubData(l,E.start*h.BYTES_PER_ELEMENT,h,E.start,E.count)}c.clearUpdateRanges()}c.onUploadCallback()}function r(a){return a.isInterleavedBufferAttribute&&(a=a.data),e.get(a)}function s(a){a.isInterleavedBufferAttribute&&(a=a.data);const c=e.get(a);c&&(i.deleteBuffer(c.buffer),e.delete(a))}function o(a,c){if(a.isInterleavedBufferAttribute&&(a=a.data),a.isGLBufferAttribute){const h=e.get(a);(!h||h.version<a.version)&&e.set(a,{buffer:a.buffer,type:a.type,bytesPerElement:a.elementSize,version:a.version});return}const l=e.get(a);if(l===void 0)e.set(a,t(a,c));else if(l.version<a.version){if(l.size!==a.array.byteLength)throw new Error("THREE.WebGLAttributes: The size of the buffer attribute's array buffer does not match the original size. Resizing buffer attributes is not supported.");n(l.buffer,a,c),l.version=a.version}}return{get:r,remove:s,update:o}}var Qb=`#ifdef USE_ALPHAHASH
	if ( diffuseColor.a < getAlphaHashThreshold( vPosition ) ) discard;
#endif`,eE=`#ifdef USE_ALPHAHASH
	const float ALPHA_HASH_SCALE = 0.05;
	float hash2D( vec2 value ) {
		return fract( 1.0e4 * sin( 17.0 * value.x + 0.1 * value.y ) * ( 0.1 + abs( sin( 13.0 * value.y + value.x ) ) ) );
	}
	float hash3D( vec3 value ) {
		return hash2D( vec2( hash2D( value.xy ), value.z ) );
	}
	float getAlphaHashThreshold( vec3 position ) {
		float maxDeriv = max(
			length( dFdx( position.xyz ) ),
			length( dFdy( position.xyz ) )
		);
		float pixScale = 1.0 / ( ALPHA_HASH_SCALE * maxDeriv );
		vec2 pixScales = vec2(
			exp2( floor( log2( pixScale ) ) ),
			exp2( ceil( log2( pixScale ) ) )
		);
		vec2 alpha = vec2(
			hash3D( floor( pixScales.x * position.xyz ) ),
			hash3D( floor( pixScales.y * position.xyz ) )
		);
		float lerpFactor = fract( log2( pixScale ) );
		float x = ( 1.0 - lerpFactor ) * alpha.x + lerpFactor * alpha.y;
		float a = min( lerpFactor, 1.0 - lerpFactor );
		vec3 cases = vec3(
			x * x / ( 2.0 * a * ( 1.0 - a ) ),
			( x - 0.5 * a ) / ( 1.0 - a ),
			1.0 - ( ( 1.0 - x ) * ( 1.0 - x ) / ( 2.0 * a * ( 1.0 - a ) ) )
		);
		float threshold = ( x < ( 1.0 - a ) )
			? ( ( x < a ) ? cases.x : cases.y )
			: cases.z;
		return clamp( threshold , 1.0e-6, 1.0 );
	}
#endif`,tE=`#ifdef USE_ALPHAMAP
	diffuseColor.a *= texture2D( alphaMap, vAlphaMapUv ).g;
#endif`,nE=`#ifdef USE_ALPHAMAP
	uniform sampler2D alphaMap;
#endif`,iE=`#ifdef USE_ALPHATEST
	#ifdef ALPHA_TO_COVERAGE
	diffuseColor.a = smoothstep( alphaTest, alphaTest + fwidth( diffuseColor.a ), diffuseColor.a );
	if ( diffuseColor.a == 0.0 ) discard;
	#else
	if ( diffuseColor.a < alphaTest ) discard;
	#endif
#endif`,rE=`#ifdef USE_ALPHATEST
	uniform float alphaTest;
#endif`,sE=`#ifdef USE_AOMAP
	float ambientOcclusion = ( texture2D( aoMap, vAoMapUv ).r - 1.0 ) * aoMapIntensity + 1.0;
	reflectedLight.indirectDiffuse *= ambientOcclusion;
	#if defined( USE_CLEARCOAT ) 
		clearcoatSpecularIndirect *= ambientOcclusion;
	#endif
	#if defined( USE_SHEEN ) 
		sheenSpecularIndirect *= ambientOcclusion;
	#endif
	#if defined( USE_ENVMAP ) && defined( STANDARD )
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		reflectedLight.indirectSpecular *= computeSpecularOcclusion( dotNV, ambientOcclusion, material.roughness );
	#endif
#endif`,oE=`#ifdef USE_AOMAP
	uniform sampler2D aoMap;
	uniform float aoMapIntensity;
#endif`,aE=`#ifdef USE_BATCHING
	#if ! defined( GL_ANGLE_multi_draw )
	#define gl_DrawID _gl_DrawID
	uniform int _gl_DrawID;
	#endif
	uniform highp sampler2D batchingTexture;
	uniform highp usampler2D batchingIdTexture;
	mat4 getBatchingMatrix( const in float i ) {
		int size = textureSize( batchingTexture, 0 ).x;
		int j = int( i ) * 4;
		int x = j % size;
		int y = j / size;
		vec4 v1 = texelFetch( batchingTexture, ivec2( x, y ), 0 );
		vec4 v2 = texelFetch( batchingTexture, ivec2( x + 1, y ), 0 );
		vec4 v3 = texelFetch( batchingTexture, ivec2( x + 2, y ), 0 );
		vec4 v4 = texelFetch( batchingTexture, ivec2( x + 3, y ), 0 );
		return mat4( v1, v2, v3, v4 );
	}
	float getIndirectIndex( const in int i ) {
		int size = textureSize( batchingIdTexture, 0 ).x;
		int x = i % size;
		int y = i / size;
		return float( texelFetch( batchingIdTexture, ivec2( x, y ), 0 ).r );
	}
#endif
#ifdef USE_BATCHING_COLOR
	uniform sampler2D batchingColorTexture;
	vec4 getBatchingColor( const in float i ) {
		int size = textureSize( batchingColorTexture, 0 ).x;
		int j = int( i );
		int x = j % size;
		int y = j / size;
		return texelFetch( batchingColorTexture, ivec2( x, y ), 0 );
	}
#endif`,lE=`#ifdef USE_BATCHING
	mat4 batchingMatrix = getBatchingMatrix( getIndirectIndex( gl_DrawID ) );
#endif`,cE=`vec3 transformed = vec3( position );
#ifdef USE_ALPHAHASH
	vPosition = vec3( position );
#endif`,uE=`vec3 objectNormal = vec3( normal );
#ifdef USE_TANGENT
	vec3 objectTangent = vec3( tangent.xyz );
#endif`,hE=`float G_BlinnPhong_Implicit( ) {
	return 0.25;
}
float D_BlinnPhong( const in float shininess, const in float dotNH ) {
	return RECIPROCAL_PI * ( shininess * 0.5 + 1.0 ) * pow( dotNH, shininess );
}
vec3 BRDF_BlinnPhong( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in vec3 specularColor, const in float shininess ) {
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNH = saturate( dot( normal, halfDir ) );
	float dotVH = saturate( dot( viewDir, halfDir ) );
	vec3 F = F_Schlick( specularColor, 1.0, dotVH );
	float G = G_BlinnPhong_Implicit( );
	float D = D_BlinnPhong( shininess, dotNH );
	return F * ( G * D );
} // validated`,fE=`#ifdef USE_IRIDESCENCE
	const mat3 XYZ_TO_REC709 = mat3(
		 3.2404542, -0.9692660,  0.0556434,
		-1.5371385,  1.8760108, -0.2040259,
		-0.4985314,  0.0415560,  1.0572252
	);
	vec3 Fresnel0ToIor( vec3 fresnel0 ) {
		vec3 sqrtF0 = sqrt( fresnel0 );
		return ( vec3( 1.0 ) + sqrtF0 ) / ( vec3( 1.0 ) - sqrtF0 );
	}
	vec3 IorToFresnel0( vec3 transmittedIor, float incidentIor ) {
		return pow2( ( transmittedIor - vec3( incidentIor ) ) / ( transmittedIor + vec3( incidentIor ) ) );
	}
	float IorToFresnel0( float transmittedIor, float incidentIor ) {
		return pow2( ( transmittedIor - incidentIor ) / ( transmittedIor + incidentIor ));
	}
	vec3 evalSensitivity( float OPD, vec3 shift ) {
		float phase = 2.0 * PI * OPD * 1.0e-9;
		vec3 val = vec3( 5.4856e-13, 4.4201e-13, 5.2481e-13 );
		vec3 pos = vec3( 1.6810e+06, 1.7953e+06, 2.2084e+06 );
		vec3 var = vec3( 4.3278e+09, 9.3046e+09, 6.6121e+09 );
		vec3 xyz = val * sqrt( 2.0 * PI * var ) * cos( pos * phase + shift ) * exp( - pow2( phase ) * var );
		xyz.x += 9.7470e-14 * sqrt( 2.0 * PI * 4.5282e+09 ) * cos( 2.2399e+06 * phase + shift[ 0 ] ) * exp( - 4.5282e+09 * pow2( phase ) );
		xyz /= 1.0685e-7;
		vec3 rgb = XYZ_TO_REC709 * xyz;
		return rgb;
	}
	vec3 evalIridescence( float outsideIOR, float eta2, float cosTheta1, float thinFilmThickness, vec3 baseF0 ) {
		vec3 I;
		float iridescenceIOR = mix( outsideIOR, eta2, smoothstep( 0.0, 0.03, thinFilmThickness ) );
		float sinTheta2Sq = pow2( outsideIOR / iridescenceIOR ) * ( 1.0 - pow2( cosTheta1 ) );
		float cosTheta2Sq = 1.0 - sinTheta2Sq;
		if ( cosTheta2Sq < 0.0 ) {
			return vec3( 1.0 );
		}
		float cosTheta2 = sqrt( cosTheta2Sq );
		float R0 = IorToFresnel0( iridescenceIOR, outsideIOR );
		float R12 = F_Schlick( R0, 1.0, cosTheta1 );
		float T121 = 1.0 - R12;
		float phi12 = 0.0;
		if ( iridescenceIOR < outsideIOR ) phi12 = PI;
		float phi21 = PI - phi12;
		vec3 baseIOR = Fresnel0ToIor( clamp( baseF0, 0.0, 0.9999 ) );		vec3 R1 = IorToFresnel0( baseIOR, iridescenceIOR );
		vec3 R23 = F_Schlick( R1, 1.0, cosTheta2 );
		vec3 phi23 = vec3( 0.0 );
		if ( baseIOR[ 0 ] < iridescenceIOR ) phi23[ 0 ] = PI;
		if ( baseIOR[ 1 ] < iridescenceIOR ) phi23[ 1 ] = PI;
		if ( baseIOR[ 2 ] < iridescenceIOR ) phi23[ 2 ] = PI;
		float OPD = 2.0 * iridescenceIOR * thinFilmThickness * cosTheta2;
		vec3 phi = vec3( phi21 ) + phi23;
		vec3 R123 = clamp( R12 * R23, 1e-5, 0.9999 );
		vec3 r123 = sqrt( R123 );
		vec3 Rs = pow2( T121 ) * R23 / ( vec3( 1.0 ) - R123 );
		vec3 C0 = R12 + Rs;
		I = C0;
		vec3 Cm = Rs - T121;
		for ( int m = 1; m <= 2; ++ m ) {
			Cm *= r123;
			vec3 Sm = 2.0 * evalSensitivity( float( m ) * OPD, float( m ) * phi );
			I += Cm * Sm;
		}
		return max( I, vec3( 0.0 ) );
	}
#endif`,dE=`#ifdef USE_BUMPMAP
	uniform sampler2D bumpMap;
	uniform float bumpScale;
	vec2 dHdxy_fwd() {
		vec2 dSTdx = dFdx( vBumpMapUv );
		vec2 dSTdy = dFdy( vBumpMapUv );
		float Hll = bumpScale * texture2D( bumpMap, vBumpMapUv ).x;
		float dBx = bumpScale * texture2D( bumpMap, vBumpMapUv + dSTdx ).x - Hll;
		float dBy = bumpScale * texture2D( bumpMap, vBumpMapUv + dSTdy ).x - Hll;
		return vec2( dBx, dBy );
	}
	vec3 perturbNormalArb( vec3 surf_pos, vec3 surf_norm, vec2 dHdxy, float faceDirection ) {
		vec3 vSigmaX = normalize( dFdx( surf_pos.xyz ) );
		vec3 vSigmaY = normalize( dFdy( surf_pos.xyz ) );
		vec3 vN = surf_norm;
		vec3 R1 = cross( vSigmaY, vN );
		vec3 R2 = cross( vN, vSigmaX );
		float fDet = dot( vSigmaX, R1 ) * faceDirection;
		vec3 vGrad = sign( fDet ) * ( dHdxy.x * R1 + dHdxy.y * R2 );
		return normalize( abs( fDet ) * surf_norm - vGrad );
	}
#endif`,pE=`#if NUM_CLIPPING_PLANES > 0
	vec4 plane;
	#ifdef ALPHA_TO_COVERAGE
		float distanceToPlane, distanceGradient;
		float clipOpacity = 1.0;
		#pragma unroll_loop_start
		for ( int i = 0; i < UNION_CLIPPING_PLANES; i ++ ) {
			plane = clippingPlanes[ i ];
			distanceToPlane = - dot( vClipPosition, plane.xyz ) + plane.w;
			distanceGradient = fwidth( distanceToPlane ) / 2.0;
			clipOpacity *= smoothstep( - distanceGradient, distanceGradient, distanceToPlane );
			if ( clipOpacity == 0.0 ) discard;
		}
		#pragma unroll_loop_end
		#if UNION_CLIPPING_PLANES < NUM_CLIPPING_PLANES
			float unionClipOpacity = 1.0;
			#pragma unroll_loop_start
			for ( int i = UNION_CLIPPING_PLANES; i < NUM_CLIPPING_PLANES; i ++ ) {
				plane = clippingPlanes[ i ];
				distanceToPlane = - dot( vClipPosition, plane.xyz ) + plane.w;
				distanceGradient = fwidth( distanceToPlane ) / 2.0;
				unionClipOpacity *= 1.0 - smoothstep( - distanceGradient, distanceGradient, distanceToPlane );
			}
			#pragma unroll_loop_end
			clipOpacity *= 1.0 - unionClipOpacity;
		#endif
		diffuseColor.a *= clipOpacity;
		if ( diffuseColor.a == 0.0 ) discard;
	#else
		#pragma unroll_loop_start
		for ( int i = 0; i < UNION_CLIPPING_PLANES; i ++ ) {
			plane = clippingPlanes[ i ];
			if ( dot( vClipPosition, plane.xyz ) > plane.w ) discard;
		}
		#pragma unroll_loop_end
		#if UNION_CLIPPING_PLANES < NUM_CLIPPING_PLANES
			bool clipped = true;
			#pragma unroll_loop_start
			for ( int i = UNION_CLIPPING_PLANES; i < NUM_CLIPPING_PLANES; i ++ ) {
				plane = clippingPlanes[ i ];
				clipped = ( dot( vClipPosition, plane.xyz ) > plane.w ) && clipped;
			}
			#pragma unroll_loop_end
			if ( clipped ) discard;
		#endif
	#endif
#endif`,mE=`#if NUM_CLIPPING_PLANES > 0
	varying vec3 vClipPosition;
	uniform vec4 clippingPlanes[ NUM_CLIPPING_PLANES ];
#endif`,gE=`#if NUM_CLIPPING_PLANES > 0
	varying vec3 vClipPosition;
#endif`,_E=`#if NUM_CLIPPING_PLANES > 0
	vClipPosition = - mvPosition.xyz;
#endif`,vE=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
	diffuseColor *= vColor;
#endif`,xE=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA )
	varying vec4 vColor;
#endif`,yE=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA ) || defined( USE_INSTANCING_COLOR ) || defined( USE_BATCHING_COLOR )
	varying vec4 vColor;
#endif`,SE=`#if defined( USE_COLOR ) || defined( USE_COLOR_ALPHA ) || defined( USE_INSTANCING_COLOR ) || defined( USE_BATCHING_COLOR )
	vColor = vec4( 1.0 );
#endif
#ifdef USE_COLOR_ALPHA
	vColor *= color;
#elif defined( USE_COLOR )
	vColor.rgb *= color;
#endif
#ifdef USE_INSTANCING_COLOR
	vColor.rgb *= instanceColor.rgb;
#endif
#ifdef USE_BATCHING_COLOR
	vColor *= getBatchingColor( getIndirectIndex( gl_DrawID ) );
#endif`,ME=`#define PI 3.141592653589793
#define PI2 6.283185307179586
#define PI_HALF 1.5707963267948966
#define RECIPROCAL_PI 0.3183098861837907
#define RECIPROCAL_PI2 0.15915494309189535
#define EPSILON 1e-6
#ifndef saturate
#define saturate( a ) clamp( a, 0.0, 1.0 )
#endif
#define whiteComplement( a ) ( 1.0 - saturate( a ) )
float pow2( const in float x ) { return x*x; }
vec3 pow2( const in vec3 x ) { return x*x; }
float pow3( const in float x ) { return x*x*x; }
float pow4( const in float x ) { float x2 = x*x; return x2*x2; }
float max3( const in vec3 v ) { return max( max( v.x, v.y ), v.z ); }
float average( const in vec3 v ) { return dot( v, vec3( 0.3333333 ) ); }
highp float rand( const in vec2 uv ) {
	const highp float a = 12.9898, b = 78.233, c = 43758.5453;
	highp float dt = dot( uv.xy, vec2( a,b ) ), sn = mod( dt, PI );
	return fract( sin( sn ) * c );
}
#ifdef HIGH_PRECISION
	float precisionSafeLength( vec3 v ) { return length( v ); }
#else
	float precisionSafeLength( vec3 v ) {
		float maxComponent = max3( abs( v ) );
		return length( v / maxComponent ) * maxComponent;
	}
#endif
struct IncidentLight {
	vec3 color;
	vec3 direction;
	bool visible;
};
struct ReflectedLight {
	vec3 directDiffuse;
	vec3 directSpecular;
	vec3 indirectDiffuse;
	vec3 indirectSpecular;
};
#ifdef USE_ALPHAHASH
	varying vec3 vPosition;
#endif
vec3 transformDirection( in vec3 dir, in mat4 matrix ) {
	return normalize( ( matrix * vec4( dir, 0.0 ) ).xyz );
}
#define inverseTransformDirection transformDirectionByInverseViewMatrix
vec3 transformNormalByInverseViewMatrix( in vec3 normal, in mat4 viewMatrix ) {
	return normalize( ( vec4( normal, 0.0 ) * viewMatrix ).xyz );
}
vec3 transformDirectionByInverseViewMatrix( in vec3 dir, in mat4 viewMatrix ) {
	return normalize( ( vec4( dir, 0.0 ) * viewMatrix ).xyz );
}
bool isPerspectiveMatrix( mat4 m ) {
	return m[ 2 ][ 3 ] == - 1.0;
}
vec2 equirectUv( in vec3 dir ) {
	float u = atan( dir.z, dir.x ) * RECIPROCAL_PI2 + 0.5;
	float v = asin( clamp( dir.y, - 1.0, 1.0 ) ) * RECIPROCAL_PI + 0.5;
	return vec2( u, v );
}
vec3 BRDF_Lambert( const in vec3 diffuseColor ) {
	return RECIPROCAL_PI * diffuseColor;
}
vec3 F_Schlick( const in vec3 f0, const in float f90, const in float dotVH ) {
	float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );
	return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );
}
float F_Schlick( const in float f0, const in float f90, const in float dotVH ) {
	float fresnel = exp2( ( - 5.55473 * dotVH - 6.98316 ) * dotVH );
	return f0 * ( 1.0 - fresnel ) + ( f90 * fresnel );
} // validated`,bE=`vec3 transformedNormal = objectNormal;
#ifdef USE_TANGENT
	vec3 transformedTangent = objectTangent;
#endif
#ifdef USE_BATCHING
	mat3 bm = mat3( batchingMatrix );
	transformedNormal /= vec3( dot( bm[ 0 ], bm[ 0 ] ), dot( bm[ 1 ], bm[ 1 ] ), dot( bm[ 2 ], bm[ 2 ] ) );
	transformedNormal = bm * transformedNormal;
	#ifdef USE_TANGENT
		transformedTangent = bm * transformedTangent;
	#endif
#endif
#ifdef USE_INSTANCING
	mat3 im = mat3( instanceMatrix );
	transformedNormal /= vec3( dot( im[ 0 ], im[ 0 ] ), dot( im[ 1 ], im[ 1 ] ), dot( im[ 2 ], im[ 2 ] ) );
	transformedNormal = im * transformedNormal;
	#ifdef USE_TANGENT
		transformedTangent = im * transformedTangent;
	#endif
#endif
transformedNormal = normalMatrix * transformedNormal;
#ifdef FLIP_SIDED
	transformedNormal = - transformedNormal;
#endif
#ifdef USE_TANGENT
	transformedTangent = ( modelViewMatrix * vec4( transformedTangent, 0.0 ) ).xyz;
#endif`,EE=`#ifdef USE_DISPLACEMENTMAP
	uniform sampler2D displacementMap;
	uniform float displacementScale;
	uniform float displacementBias;
#endif`,wE=`#ifdef USE_DISPLACEMENTMAP
	transformed += normalize( objectNormal ) * ( texture2D( displacementMap, vDisplacementMapUv ).x * displacementScale + displacementBias );
#endif`,AE=`#ifdef USE_EMISSIVEMAP
	vec4 emissiveColor = texture2D( emissiveMap, vEmissiveMapUv );
	#ifdef DECODE_VIDEO_TEXTURE_EMISSIVE
		emissiveColor = sRGBTransferEOTF( emissiveColor );
	#endif
	totalEmissiveRadiance *= emissiveColor.rgb;
#endif`,TE=`#ifdef USE_EMISSIVEMAP
	uniform sampler2D emissiveMap;
#endif`,RE="gl_FragColor = linearToOutputTexel( gl_FragColor );",CE=`vec4 LinearTransferOETF( in vec4 value ) {
	return value;
}
vec4 sRGBTransferEOTF( in vec4 value ) {
	return vec4( mix( pow( value.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), value.rgb * 0.0773993808, vec3( lessThanEqual( value.rgb, vec3( 0.04045 ) ) ) ), value.a );
}
vec4 sRGBTransferOETF( in vec4 value ) {
	return vec4( mix( pow( value.rgb, vec3( 0.41666 ) ) * 1.055 - vec3( 0.055 ), value.rgb * 12.92, vec3( lessThanEqual( value.rgb, vec3( 0.0031308 ) ) ) ), value.a );
}`,PE=`#ifdef USE_ENVMAP
	#ifdef ENV_WORLDPOS
		vec3 cameraToFrag;
		if ( isOrthographic ) {
			cameraToFrag = normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) );
		} else {
			cameraToFrag = normalize( vWorldPosition - cameraPosition );
		}
		vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
		#ifdef ENVMAP_MODE_REFLECTION
			vec3 reflectVec = reflect( cameraToFrag, worldNormal );
		#else
			vec3 reflectVec = refract( cameraToFrag, worldNormal, refractionRatio );
		#endif
	#else
		vec3 reflectVec = vReflect;
	#endif
	#ifdef ENVMAP_TYPE_CUBE
		vec4 envColor = textureCube( envMap, envMapRotation * reflectVec );
		#ifdef ENVMAP_BLENDING_MULTIPLY
			outgoingLight = mix( outgoingLight, outgoingLight * envColor.xyz, specularStrength * reflectivity );
		#elif defined( ENVMAP_BLENDING_MIX )
			outgoingLight = mix( outgoingLight, envColor.xyz, specularStrength * reflectivity );
		#elif defined( ENVMAP_BLENDING_ADD )
			outgoingLight += envColor.xyz * specularStrength * reflectivity;
		#endif
	#endif
#endif`,LE=`#ifdef USE_ENVMAP
	uniform float envMapIntensity;
	uniform mat3 envMapRotation;
	uniform samplerCube envMap;
	#ifdef ENVMAP_TYPE_PMREM
		float roughnessToMip( const in float roughness ) {
			float r = clamp( roughness, 0.0, 1.0 );
			return ENVMAP_MAX_LOD * r * ( 2.0 - r );
		}
	#endif
#endif`,DE=`#ifdef USE_ENVMAP
	uniform float reflectivity;
	#if defined( USE_BUMPMAP ) || defined( USE_NORMALMAP ) || defined( PHONG ) || defined( LAMBERT )
		#define ENV_WORLDPOS
	#endif
	#ifdef ENV_WORLDPOS
		varying vec3 vWorldPosition;
		uniform float refractionRatio;
	#else
		varying vec3 vReflect;
	#endif
#endif`,IE=`#ifdef USE_ENVMAP
	#if defined( USE_BUMPMAP ) || defined( USE_NORMALMAP ) || defined( PHONG ) || defined( LAMBERT )
		#define ENV_WORLDPOS
	#endif
	#ifdef ENV_WORLDPOS
		
		varying vec3 vWorldPosition;
	#else
		varying vec3 vReflect;
		uniform float refractionRatio;
	#endif
#endif`,NE=`#ifdef USE_ENVMAP
	#ifdef ENV_WORLDPOS
		vWorldPosition = worldPosition.xyz;
	#else
		vec3 cameraToVertex;
		if ( isOrthographic ) {
			cameraToVertex = normalize( vec3( - viewMatrix[ 0 ][ 2 ], - viewMatrix[ 1 ][ 2 ], - viewMatrix[ 2 ][ 2 ] ) );
		} else {
			cameraToVertex = normalize( worldPosition.xyz - cameraPosition );
		}
		vec3 worldNormal = transformNormalByInverseViewMatrix( transformedNormal, viewMatrix );
		#ifdef ENVMAP_MODE_REFLECTION
			vReflect = reflect( cameraToVertex, worldNormal );
		#else
			vReflect = refract( cameraToVertex, worldNormal, refractionRatio );
		#endif
	#endif
#endif`,UE=`#ifdef USE_FOG
	vFogDepth = - mvPosition.z;
#endif`,OE=`#ifdef USE_FOG
	varying float vFogDepth;
#endif`,FE=`#ifdef USE_FOG
	#ifdef FOG_EXP2
		float fogFactor = 1.0 - exp( - fogDensity * fogDensity * vFogDepth * vFogDepth );
	#else
		float fogFactor = smoothstep( fogNear, fogFar, vFogDepth );
	#endif
	gl_FragColor.rgb = mix( gl_FragColor.rgb, fogColor, fogFactor );
#endif`,kE=`#ifdef USE_FOG
	uniform vec3 fogColor;
	varying float vFogDepth;
	#ifdef FOG_EXP2
		uniform float fogDensity;
	#else
		uniform float fogNear;
		uniform float fogFar;
	#endif
#endif`,BE=`#ifdef USE_GRADIENTMAP
	uniform sampler2D gradientMap;
#endif
vec3 getGradientIrradiance( vec3 normal, vec3 lightDirection ) {
	float dotNL = dot( normal, lightDirection );
	vec2 coord = vec2( dotNL * 0.5 + 0.5, 0.0 );
	#ifdef USE_GRADIENTMAP
		return vec3( texture2D( gradientMap, coord ).r );
	#else
		vec2 fw = fwidth( coord ) * 0.5;
		return mix( vec3( 0.7 ), vec3( 1.0 ), smoothstep( 0.7 - fw.x, 0.7 + fw.x, coord.x ) );
	#endif
}`,zE=`#ifdef USE_LIGHTMAP
	uniform sampler2D lightMap;
	uniform float lightMapIntensity;
#endif`,HE=`LambertMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.specularStrength = specularStrength;`,GE=`varying vec3 vViewPosition;
struct LambertMaterial {
	vec3 diffuseColor;
	float specularStrength;
};
void RE_Direct_Lambert( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in LambertMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
void RE_IndirectDiffuse_Lambert( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in LambertMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_Lambert
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Lambert`,VE=`uniform bool receiveShadow;
uniform vec3 ambientLightColor;
#if defined( USE_LIGHT_PROBES )
	uniform vec3 lightProbe[ 9 ];
#endif
vec3 shGetIrradianceAt( in vec3 normal, in vec3 shCoefficients[ 9 ] ) {
	float x = normal.x, y = normal.y, z = normal.z;
	vec3 result = shCoefficients[ 0 ] * 0.886227;
	result += shCoefficients[ 1 ] * 2.0 * 0.511664 * y;
	result += shCoefficients[ 2 ] * 2.0 * 0.511664 * z;
	result += shCoefficients[ 3 ] * 2.0 * 0.511664 * x;
	result += shCoefficients[ 4 ] * 2.0 * 0.429043 * x * y;
	result += shCoefficients[ 5 ] * 2.0 * 0.429043 * y * z;
	result += shCoefficients[ 6 ] * ( 0.743125 * z * z - 0.247708 );
	result += shCoefficients[ 7 ] * 2.0 * 0.429043 * x * z;
	result += shCoefficients[ 8 ] * 0.429043 * ( x * x - y * y );
	return result;
}
vec3 getLightProbeIrradiance( const in vec3 lightProbe[ 9 ], const in vec3 normal ) {
	vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
	vec3 irradiance = shGetIrradianceAt( worldNormal, lightProbe );
	return irradiance;
}
vec3 getAmbientLightIrradiance( const in vec3 ambientLightColor ) {
	vec3 irradiance = ambientLightColor;
	return irradiance;
}
float getDistanceAttenuation( const in float lightDistance, const in float cutoffDistance, const in float decayExponent ) {
	float distanceFalloff = 1.0 / max( pow( lightDistance, decayExponent ), 0.01 );
	if ( cutoffDistance > 0.0 ) {
		distanceFalloff *= pow2( saturate( 1.0 - pow4( lightDistance / cutoffDistance ) ) );
	}
	return distanceFalloff;
}
float getSpotAttenuation( const in float coneCosine, const in float penumbraCosine, const in float angleCosine ) {
	return smoothstep( coneCosine, penumbraCosine, angleCosine );
}
#if NUM_SUN_LIGHTS > 0
	struct SunLight {
		vec3 direction;
		vec3 color;
	};
	uniform SunLight sunLights[ NUM_SUN_LIGHTS ];
	void getSunLightInfo( const in SunLight sunLight, out IncidentLight light ) {
		light.color = sunLight.color;
		light.direction = sunLight.direction;
		light.visible = true;
	}
#endif
#if NUM_DIR_LIGHTS > 0
	struct DirectionalLight {
		vec3 direction;
		vec3 color;
	};
	uniform DirectionalLight directionalLights[ NUM_DIR_LIGHTS ];
	void getDirectionalLightInfo( const in DirectionalLight directionalLight, out IncidentLight light ) {
		light.color = directionalLight.color;
		light.direction = directionalLight.direction;
		light.visible = true;
	}
#endif
#if NUM_POINT_LIGHTS > 0
	struct PointLight {
		vec3 position;
		vec3 color;
		float distance;
		float decay;
	};
	uniform PointLight pointLights[ NUM_POINT_LIGHTS ];
	void getPointLightInfo( const in PointLight pointLight, const in vec3 geometryPosition, out IncidentLight light ) {
		vec3 lVector = pointLight.position - geometryPosition;
		light.direction = normalize( lVector );
		float lightDistance = length( lVector );
		light.color = pointLight.color;
		light.color *= getDistanceAttenuation( lightDistance, pointLight.distance, pointLight.decay );
		light.visible = ( light.color != vec3( 0.0 ) );
	}
#endif
#if NUM_SPOT_LIGHTS > 0
	struct SpotLight {
		vec3 position;
		vec3 direction;
		vec3 color;
		float distance;
		float decay;
		float coneCos;
		float penumbraCos;
	};
	uniform SpotLight spotLights[ NUM_SPOT_LIGHTS ];
	void getSpotLightInfo( const in SpotLight spotLight, const in vec3 geometryPosition, out IncidentLight light ) {
		vec3 lVector = spotLight.position - geometryPosition;
		light.direction = normalize( lVector );
		float angleCos = dot( light.direction, spotLight.direction );
		float spotAttenuation = getSpotAttenuation( spotLight.coneCos, spotLight.penumbraCos, angleCos );
		if ( spotAttenuation > 0.0 ) {
			float lightDistance = length( lVector );
			light.color = spotLight.color * spotAttenuation;
			light.color *= getDistanceAttenuation( lightDistance, spotLight.distance, spotLight.decay );
			light.visible = ( light.color != vec3( 0.0 ) );
		} else {
			light.color = vec3( 0.0 );
			light.visible = false;
		}
	}
#endif
#if NUM_RECT_AREA_LIGHTS > 0
	struct RectAreaLight {
		vec3 color;
		vec3 position;
		vec3 halfWidth;
		vec3 halfHeight;
	};
	uniform sampler2D ltc_1;	uniform sampler2D ltc_2;
	uniform RectAreaLight rectAreaLights[ NUM_RECT_AREA_LIGHTS ];
#endif
#if NUM_HEMI_LIGHTS > 0
	struct HemisphereLight {
		vec3 direction;
		vec3 skyColor;
		vec3 groundColor;
	};
	uniform HemisphereLight hemisphereLights[ NUM_HEMI_LIGHTS ];
	vec3 getHemisphereLightIrradiance( const in HemisphereLight hemiLight, const in vec3 normal ) {
		float dotNL = dot( normal, hemiLight.direction );
		float hemiDiffuseWeight = 0.5 * dotNL + 0.5;
		vec3 irradiance = mix( hemiLight.groundColor, hemiLight.skyColor, hemiDiffuseWeight );
		return irradiance;
	}
#endif
#include <lightprobes_pars_fragment>`,WE=`#ifdef USE_ENVMAP
	vec3 getIBLIrradiance( const in vec3 normal ) {
		#ifdef ENVMAP_TYPE_PMREM
			vec3 worldNormal = transformNormalByInverseViewMatrix( normal, viewMatrix );
			vec4 envMapColor = textureLod( envMap, envMapRotation * worldNormal, ENVMAP_MAX_LOD );
			return PI * envMapColor.rgb * envMapIntensity;
		#else
			return vec3( 0.0 );
		#endif
	}
	vec3 getIBLRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness ) {
		#ifdef ENVMAP_TYPE_PMREM
			vec3 reflectVec = reflect( - viewDir, normal );
			reflectVec = normalize( mix( reflectVec, normal, pow4( roughness ) ) );
			reflectVec = transformDirectionByInverseViewMatrix( reflectVec, viewMatrix );
			vec4 envMapColor = textureLod( envMap, envMapRotation * reflectVec, roughnessToMip( roughness ) );
			return envMapColor.rgb * envMapIntensity;
		#else
			return vec3( 0.0 );
		#endif
	}
	#ifdef USE_RETROREFLECTION
		vec3 getIBLRetroRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness ) {
			#ifdef ENVMAP_TYPE_PMREM
				vec3 retroVec = normalize( mix( viewDir, normal, pow4( roughness ) ) );
				retroVec = transformDirectionByInverseViewMatrix( retroVec, viewMatrix );
				vec4 envMapColor = textureLod( envMap, envMapRotation * retroVec, roughnessToMip( roughness ) );
				return envMapColor.rgb * envMapIntensity;
			#else
				return vec3( 0.0 );
			#endif
		}
	#endif
	#ifdef USE_ANISOTROPY
		vec3 getIBLAnisotropyRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness, const in vec3 bitangent, const in float anisotropy ) {
			#ifdef ENVMAP_TYPE_PMREM
				vec3 bentNormal = cross( bitangent, viewDir );
				bentNormal = normalize( cross( bentNormal, bitangent ) );
				bentNormal = normalize( mix( bentNormal, normal, pow2( pow2( 1.0 - anisotropy * ( 1.0 - roughness ) ) ) ) );
				return getIBLRadiance( viewDir, bentNormal, roughness );
			#else
				return vec3( 0.0 );
			#endif
		}
		#ifdef USE_RETROREFLECTION
			vec3 getIBLAnisotropyRetroRadiance( const in vec3 viewDir, const in vec3 normal, const in float roughness, const in vec3 bitangent, const in float anisotropy ) {
				#ifdef ENVMAP_TYPE_PMREM
					vec3 bentNormal = cross( bitangent, viewDir );
					bentNormal = normalize( cross( bentNormal, bitangent ) );
					bentNormal = normalize( mix( bentNormal, normal, pow2( pow2( 1.0 - anisotropy * ( 1.0 - roughness ) ) ) ) );
					return getIBLRetroRadiance( viewDir, bentNormal, roughness );
				#else
					return vec3( 0.0 );
				#endif
			}
		#endif
	#endif
#endif`,XE=`ToonMaterial material;
material.diffuseColor = diffuseColor.rgb;`,YE=`varying vec3 vViewPosition;
struct ToonMaterial {
	vec3 diffuseColor;
};
void RE_Direct_Toon( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in ToonMaterial material, inout ReflectedLight reflectedLight ) {
	vec3 irradiance = getGradientIrradiance( geometryNormal, directLight.direction ) * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
void RE_IndirectDiffuse_Toon( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in ToonMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_Toon
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Toon`,qE=`BlinnPhongMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.specularColor = specular;
material.specularShininess = shininess;
material.specularStrength = specularStrength;`,$E=`varying vec3 vViewPosition;
struct BlinnPhongMaterial {
	vec3 diffuseColor;
	vec3 specularColor;
	float specularShininess;
	float specularStrength;
};
void RE_Direct_BlinnPhong( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in BlinnPhongMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	reflectedLight.directDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
	reflectedLight.directSpecular += irradiance * BRDF_BlinnPhong( directLight.direction, geometryViewDir, geometryNormal, material.specularColor, material.specularShininess ) * material.specularStrength;
}
void RE_IndirectDiffuse_BlinnPhong( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in BlinnPhongMaterial material, inout ReflectedLight reflectedLight ) {
	reflectedLight.indirectDiffuse += irradiance * BRDF_Lambert( material.diffuseColor );
}
#define RE_Direct				RE_Direct_BlinnPhong
#define RE_IndirectDiffuse		RE_IndirectDiffuse_BlinnPhong`,ZE=`PhysicalMaterial material;
material.diffuseColor = diffuseColor.rgb;
material.diffuseContribution = diffuseColor.rgb * ( 1.0 - metalnessFactor );
material.metalness = metalnessFactor;
vec3 dxy = max( abs( dFdx( nonPerturbedNormal ) ), abs( dFdy( nonPerturbedNormal ) ) );
float geometryRoughness = max( max( dxy.x, dxy.y ), dxy.z );
material.roughness = max( roughnessFactor, 0.045 );
material.roughness += geometryRoughness;
material.roughness = min( material.roughness, 1.0 );
#ifdef USE_DIFFUSE_ROUGHNESS
	float diffuseRoughnessFactor = diffuseRoughness;
	#ifdef USE_DIFFUSE_ROUGHNESSMAP
		diffuseRoughnessFactor *= texture2D( diffuseRoughnessMap, vDiffuseRoughnessMapUv ).r;
	#endif
	material.diffuseRoughness = saturate( diffuseRoughnessFactor );
#endif
#ifdef IOR
	material.ior = ior;
	#ifdef USE_SPECULAR
		float specularIntensityFactor = specularIntensity;
		vec3 specularColorFactor = specularColor;
		#ifdef USE_SPECULAR_COLORMAP
			specularColorFactor *= texture2D( specularColorMap, vSpecularColorMapUv ).rgb;
		#endif
		#ifdef USE_SPECULAR_INTENSITYMAP
			specularIntensityFactor *= texture2D( specularIntensityMap, vSpecularIntensityMapUv ).a;
		#endif
		material.specularF90 = mix( specularIntensityFactor, 1.0, metalnessFactor );
	#else
		float specularIntensityFactor = 1.0;
		vec3 specularColorFactor = vec3( 1.0 );
		material.specularF90 = 1.0;
	#endif
	material.specularColor = min( pow2( ( material.ior - 1.0 ) / ( material.ior + 1.0 ) ) * specularColorFactor, vec3( 1.0 ) ) * specularIntensityFactor;
	material.specularColorBlended = mix( material.specularColor, diffuseColor.rgb, metalnessFactor );
#else
	material.specularColor = vec3( 0.04 );
	material.specularColorBlended = mix( material.specularColor, diffuseColor.rgb, metalnessFactor );
	material.specularF90 = 1.0;
#endif
#ifdef USE_CLEARCOAT
	material.clearcoat = clearcoat;
	material.clearcoatRoughness = clearcoatRoughness;
	material.clearcoatF0 = vec3( 0.04 );
	material.clearcoatF90 = 1.0;
	#ifdef USE_CLEARCOATMAP
		material.clearcoat *= texture2D( clearcoatMap, vClearcoatMapUv ).x;
	#endif
	#ifdef USE_CLEARCOAT_ROUGHNESSMAP
		material.clearcoatRoughness *= texture2D( clearcoatRoughnessMap, vClearcoatRoughnessMapUv ).y;
	#endif
	material.clearcoat = saturate( material.clearcoat );	material.clearcoatRoughness = max( material.clearcoatRoughness, 0.045 );
	material.clearcoatRoughness += geometryRoughness;
	material.clearcoatRoughness = min( material.clearcoatRoughness, 1.0 );
#endif
#ifdef USE_DISPERSION
	material.dispersion = dispersion;
#endif
#ifdef USE_RETROREFLECTION
	material.retroreflectivity = retroreflectivity;
#endif
#ifdef USE_IRIDESCENCE
	material.iridescence = iridescence;
	material.iridescenceIOR = iridescenceIOR;
	#ifdef USE_IRIDESCENCEMAP
		material.iridescence *= texture2D( iridescenceMap, vIridescenceMapUv ).r;
	#endif
	#ifdef USE_IRIDESCENCE_THICKNESSMAP
		material.iridescenceThickness = (iridescenceThicknessMaximum - iridescenceThicknessMinimum) * texture2D( iridescenceThicknessMap, vIridescenceThicknessMapUv ).g + iridescenceThicknessMinimum;
	#else
		material.iridescenceThickness = iridescenceThicknessMaximum;
	#endif
#endif
#ifdef USE_SHEEN
	material.sheenColor = sheenColor;
	#ifdef USE_SHEEN_COLORMAP
		material.sheenColor *= texture2D( sheenColorMap, vSheenColorMapUv ).rgb;
	#endif
	material.sheenRoughness = clamp( sheenRoughness, 0.0001, 1.0 );
	#ifdef USE_SHEEN_ROUGHNESSMAP
		material.sheenRoughness *= texture2D( sheenRoughnessMap, vSheenRoughnessMapUv ).a;
	#endif
#endif
#ifdef USE_ANISOTROPY
	#ifdef USE_ANISOTROPYMAP
		mat2 anisotropyMat = mat2( anisotropyVector.x, anisotropyVector.y, - anisotropyVector.y, anisotropyVector.x );
		vec3 anisotropyPolar = texture2D( anisotropyMap, vAnisotropyMapUv ).rgb;
		vec2 anisotropyV = anisotropyMat * normalize( 2.0 * anisotropyPolar.rg - vec2( 1.0 ) ) * anisotropyPolar.b;
	#else
		vec2 anisotropyV = anisotropyVector;
	#endif
	material.anisotropy = length( anisotropyV );
	if( material.anisotropy == 0.0 ) {
		anisotropyV = vec2( 1.0, 0.0 );
	} else {
		anisotropyV /= material.anisotropy;
		material.anisotropy = saturate( material.anisotropy );
	}
	material.alphaT = mix( pow2( material.roughness ), 1.0, pow2( material.anisotropy ) );
	material.anisotropyT = tbn[ 0 ] * anisotropyV.x + tbn[ 1 ] * anisotropyV.y;
	material.anisotropyB = tbn[ 1 ] * anisotropyV.x - tbn[ 0 ] * anisotropyV.y;
#endif`,KE=`uniform sampler2D dfgLUT;
struct PhysicalMaterial {
	vec3 diffuseColor;
	vec3 diffuseContribution;
	vec3 specularColor;
	vec3 specularColorBlended;
	float roughness;
	float metalness;
	float specularF90;
	float dispersion;
	vec2 dfg;
	vec3 multiScatteringCompensation;
	#ifdef USE_DIFFUSE_ROUGHNESS
		float diffuseRoughness;
	#endif
	#ifdef USE_RETROREFLECTION
		float retroreflectivity;
	#endif
	#ifdef USE_CLEARCOAT
		float clearcoat;
		float clearcoatRoughness;
		vec3 clearcoatF0;
		float clearcoatF90;
	#endif
	#ifdef USE_IRIDESCENCE
		float iridescence;
		float iridescenceIOR;
		float iridescenceThickness;
		vec3 iridescenceFresnel;
		vec3 iridescenceF0Dielectric;
		vec3 iridescenceF0Metallic;
	#endif
	#ifdef USE_SHEEN
		vec3 sheenColor;
		float sheenRoughness;
	#endif
	#ifdef IOR
		float ior;
	#endif
	#ifdef USE_TRANSMISSION
		float transmission;
		float transmissionAlpha;
		float thickness;
		float attenuationDistance;
		vec3 attenuationColor;
	#endif
	#ifdef USE_ANISOTROPY
		float anisotropy;
		float alphaT;
		vec3 anisotropyT;
		vec3 anisotropyB;
	#endif
};
vec3 clearcoatSpecularDirect = vec3( 0.0 );
vec3 clearcoatSpecularIndirect = vec3( 0.0 );
vec3 sheenSpecularDirect = vec3( 0.0 );
vec3 sheenSpecularIndirect = vec3(0.0 );
vec3 Schlick_to_F0( const in vec3 f, const in float f90, const in float dotVH ) {
    float x = clamp( 1.0 - dotVH, 0.0, 1.0 );
    float x2 = x * x;
    float x5 = clamp( x * x2 * x2, 0.0, 0.9999 );
    return ( f - vec3( f90 ) * x5 ) / ( 1.0 - x5 );
}
#ifdef USE_DIFFUSE_ROUGHNESS
	const float EON_EPSILON = 1e-7;
	float FON_DirectionalAlbedo( const in float mu, const in float roughness, const in float A ) {
		float muComp = 1.0 - mu;
		float gOverPi = muComp * ( 0.0571085289 + muComp * ( 0.491881867 + muComp * ( - 0.332181442 + muComp * 0.0714429953 ) ) );
		return A * ( 1.0 + roughness * gOverPi );
	}
	vec3 BRDF_EON( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in vec3 diffuseColor, const in float roughness ) {
		vec3 rho = saturate( diffuseColor );
		if ( roughness <= EON_EPSILON ) return BRDF_Lambert( rho );
		float dotNL = saturate( dot( normal, lightDir ) );
		float dotNV = saturate( dot( normal, viewDir ) );
		float s = dot( lightDir, viewDir ) - dotNL * dotNV;
		float sOverT = ( s > 0.0 ) ? s / max( max( dotNL, dotNV ), EON_EPSILON ) : s;
		float A = 1.0 / ( 1.0 + ( 0.5 - 2.0 / ( 3.0 * PI ) ) * roughness );
		vec3 singleScatter = rho * RECIPROCAL_PI * A * ( 1.0 + roughness * sOverT );
		float averageAlbedo = A * ( 1.0 + ( 2.0 / 3.0 - 28.0 / ( 15.0 * PI ) ) * roughness );
		float albedoV = FON_DirectionalAlbedo( dotNV, roughness, A );
		float albedoL = FON_DirectionalAlbedo( dotNL, roughness, A );
		vec3 rhoMultiScatter = rho * rho * averageAlbedo / max( vec3( EON_EPSILON ), vec3( 1.0 ) - rho * ( 1.0 - averageAlbedo ) );
		vec3 multiScatter = rhoMultiScatter * RECIPROCAL_PI
			* max( EON_EPSILON, 1.0 - albedoV )
			* max( EON_EPSILON, 1.0 - albedoL )
			/ max( EON_EPSILON, 1.0 - averageAlbedo );
		return singleScatter + multiScatter;
	}
	vec3 EON_DirectionalAlbedo( const in vec3 diffuseColor, const in float roughness, const in float dotNV ) {
		vec3 rho = saturate( diffuseColor );
		if ( roughness <= EON_EPSILON ) return rho;
		float A = 1.0 / ( 1.0 + ( 0.5 - 2.0 / ( 3.0 * PI ) ) * roughness );
		float directionalAlbedo = FON_DirectionalAlbedo( dotNV, roughness, A );
		float averageAlbedo = A * ( 1.0 + ( 2.0 / 3.0 - 28.0 / ( 15.0 * PI ) ) * roughness );
		vec3 rhoMultiScatter = rho * rho * averageAlbedo / max( vec3( EON_EPSILON ), vec3( 1.0 ) - rho * ( 1.0 - averageAlbedo ) );
		return rho * directionalAlbedo + rhoMultiScatter * ( 1.0 - directionalAlbedo );
	}
#endif
float V_GGX_SmithCorrelated( const in float alpha, const in float dotNL, const in float dotNV ) {
	float a2 = pow2( alpha );
	float gv = dotNL * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNV ) );
	float gl = dotNV * sqrt( a2 + ( 1.0 - a2 ) * pow2( dotNL ) );
	return 0.5 / max( gv + gl, EPSILON );
}
float D_GGX( const in float alpha, const in float dotNH ) {
	float a2 = pow2( alpha );
	float denom = pow2( dotNH ) * ( a2 - 1.0 ) + 1.0;
	return RECIPROCAL_PI * a2 / pow2( denom );
}
#ifdef USE_ANISOTROPY
	float V_GGX_SmithCorrelated_Anisotropic( const in float alphaT, const in float alphaB, const in float dotTV, const in float dotBV, const in float dotTL, const in float dotBL, const in float dotNV, const in float dotNL ) {
		float gv = dotNL * length( vec3( alphaT * dotTV, alphaB * dotBV, dotNV ) );
		float gl = dotNV * length( vec3( alphaT * dotTL, alphaB * dotBL, dotNL ) );
		return 0.5 / max( gv + gl, EPSILON );
	}
	float D_GGX_Anisotropic( const in float alphaT, const in float alphaB, const in float dotNH, const in float dotTH, const in float dotBH ) {
		float a2 = alphaT * alphaB;
		highp vec3 v = vec3( alphaB * dotTH, alphaT * dotBH, a2 * dotNH );
		highp float v2 = dot( v, v );
		float w2 = a2 / v2;
		return RECIPROCAL_PI * a2 * pow2 ( w2 );
	}
#endif
#ifdef USE_CLEARCOAT
	vec3 BRDF_GGX_Clearcoat( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in PhysicalMaterial material) {
		vec3 f0 = material.clearcoatF0;
		float f90 = material.clearcoatF90;
		float roughness = max( material.clearcoatRoughness, 0.045 );
		float alpha = pow2( roughness );
		vec3 halfDir = normalize( lightDir + viewDir );
		float dotNL = saturate( dot( normal, lightDir ) );
		float dotNV = saturate( dot( normal, viewDir ) );
		float dotNH = saturate( dot( normal, halfDir ) );
		float dotVH = saturate( dot( viewDir, halfDir ) );
		vec3 F = F_Schlick( f0, f90, dotVH );
		float V = V_GGX_SmithCorrelated( alpha, dotNL, dotNV );
		float D = D_GGX( alpha, dotNH );
		return F * ( V * D );
	}
#endif
vec3 BRDF_GGX( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, const in PhysicalMaterial material ) {
	vec3 f0 = material.specularColorBlended;
	float f90 = material.specularF90;
	float roughness = max( material.roughness, 0.045 );
	float alpha = pow2( roughness );
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNL = saturate( dot( normal, lightDir ) );
	float dotNV = saturate( dot( normal, viewDir ) );
	float dotNH = saturate( dot( normal, halfDir ) );
	float dotVH = saturate( dot( viewDir, halfDir ) );
	vec3 F = F_Schlick( f0, f90, dotVH );
	#ifdef USE_IRIDESCENCE
		F = mix( F, material.iridescenceFresnel, material.iridescence );
	#endif
	#ifdef USE_ANISOTROPY
		float dotTL = dot( material.anisotropyT, lightDir );
		float dotTV = dot( material.anisotropyT, viewDir );
		float dotTH = dot( material.anisotropyT, halfDir );
		float dotBL = dot( material.anisotropyB, lightDir );
		float dotBV = dot( material.anisotropyB, viewDir );
		float dotBH = dot( material.anisotropyB, halfDir );
		float alphaT = max( material.alphaT, alpha );
		float V = V_GGX_SmithCorrelated_Anisotropic( alphaT, alpha, dotTV, dotBV, dotTL, dotBL, dotNV, dotNL );
		float D = D_GGX_Anisotropic( alphaT, alpha, dotNH, dotTH, dotBH );
	#else
		float V = V_GGX_SmithCorrelated( alpha, dotNL, dotNV );
		float D = D_GGX( alpha, dotNH );
	#endif
	return F * ( V * D );
}
vec2 LTC_Uv( const in vec3 N, const in vec3 V, const in float roughness ) {
	const float LUT_SIZE = 64.0;
	const float LUT_SCALE = ( LUT_SIZE - 1.0 ) / LUT_SIZE;
	const float LUT_BIAS = 0.5 / LUT_SIZE;
	float dotNV = saturate( dot( N, V ) );
	vec2 uv = vec2( roughness, sqrt( 1.0 - dotNV ) );
	uv = uv * LUT_SCALE + LUT_BIAS;
	return uv;
}
float LTC_ClippedSphereFormFactor( const in vec3 f ) {
	float l = length( f );
	return max( ( l * l + f.z ) / ( l + 1.0 ), 0.0 );
}
vec3 LTC_EdgeVectorFormFactor( const in vec3 v1, const in vec3 v2 ) {
	float x = dot( v1, v2 );
	float y = abs( x );
	float a = 0.8543985 + ( 0.4965155 + 0.0145206 * y ) * y;
	float b = 3.4175940 + ( 4.1616724 + y ) * y;
	float v = a / b;
	float theta_sintheta = ( x > 0.0 ) ? v : 0.5 * inversesqrt( max( 1.0 - x * x, 1e-7 ) ) - v;
	return cross( v1, v2 ) * theta_sintheta;
}
vec3 LTC_Evaluate( const in vec3 N, const in vec3 V, const in vec3 P, const in mat3 mInv, const in vec3 rectCoords[ 4 ] ) {
	vec3 v1 = rectCoords[ 1 ] - rectCoords[ 0 ];
	vec3 v2 = rectCoords[ 3 ] - rectCoords[ 0 ];
	vec3 lightNormal = cross( v1, v2 );
	if( dot( lightNormal, P - rectCoords[ 0 ] ) < 0.0 ) return vec3( 0.0 );
	vec3 T1, T2;
	T1 = normalize( V - N * dot( V, N ) );
	T2 = - cross( N, T1 );
	mat3 mat = mInv * transpose( mat3( T1, T2, N ) );
	vec3 coords[ 4 ];
	coords[ 0 ] = mat * ( rectCoords[ 0 ] - P );
	coords[ 1 ] = mat * ( rectCoords[ 1 ] - P );
	coords[ 2 ] = mat * ( rectCoords[ 2 ] - P );
	coords[ 3 ] = mat * ( rectCoords[ 3 ] - P );
	coords[ 0 ] = normalize( coords[ 0 ] );
	coords[ 1 ] = normalize( coords[ 1 ] );
	coords[ 2 ] = normalize( coords[ 2 ] );
	coords[ 3 ] = normalize( coords[ 3 ] );
	vec3 vectorFormFactor = vec3( 0.0 );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 0 ], coords[ 1 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 1 ], coords[ 2 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 2 ], coords[ 3 ] );
	vectorFormFactor += LTC_EdgeVectorFormFactor( coords[ 3 ], coords[ 0 ] );
	float result = LTC_ClippedSphereFormFactor( vectorFormFactor );
	return vec3( result );
}
#if defined( USE_SHEEN )
float D_Charlie( float roughness, float dotNH ) {
	float alpha = pow2( roughness );
	float invAlpha = 1.0 / alpha;
	float cos2h = dotNH * dotNH;
	float sin2h = max( 1.0 - cos2h, 0.0078125 );
	return ( 2.0 + invAlpha ) * pow( sin2h, invAlpha * 0.5 ) / ( 2.0 * PI );
}
float V_Neubelt( float dotNV, float dotNL ) {
	return saturate( 1.0 / ( 4.0 * ( dotNL + dotNV - dotNL * dotNV ) ) );
}
vec3 BRDF_Sheen( const in vec3 lightDir, const in vec3 viewDir, const in vec3 normal, vec3 sheenColor, const in float sheenRoughness ) {
	vec3 halfDir = normalize( lightDir + viewDir );
	float dotNL = saturate( dot( normal, lightDir ) );
	float dotNV = saturate( dot( normal, viewDir ) );
	float dotNH = saturate( dot( normal, halfDir ) );
	float D = D_Charlie( sheenRoughness, dotNH );
	float V = V_Neubelt( dotNV, dotNL );
	return sheenColor * ( D * V );
}
#endif
float IBLSheenBRDF( const in vec3 normal, const in vec3 viewDir, const in float roughness ) {
	float dotNV = saturate( dot( normal, viewDir ) );
	float r2 = roughness * roughness;
	float rInv = 1.0 / ( roughness + 0.1 );
	float a = -1.9362 + 1.0678 * roughness + 0.4573 * r2 - 0.8469 * rInv;
	float b = -0.6014 + 0.5538 * roughness - 0.4670 * r2 - 0.1255 * rInv;
	float DG = exp( a * dotNV + b );
	return saturate( DG );
}
vec3 EnvironmentBRDF( const in vec3 normal, const in vec3 viewDir, const in vec3 specularColor, const in float specularF90, const in float roughness ) {
	float dotNV = saturate( dot( normal, viewDir ) );
	vec2 fab = texture2D( dfgLUT, vec2( roughness, dotNV ) ).rg;
	return specularColor * fab.x + specularF90 * fab.y;
}
#ifdef USE_IRIDESCENCE
void computeMultiscatteringIridescence( const in vec2 fab, const in vec3 specularColor, const in float specularF90, const in float iridescence, const in vec3 iridescenceF0, inout vec3 singleScatter, inout vec3 multiScatter ) {
#else
void computeMultiscattering( const in vec2 fab, const in vec3 specularColor, const in float specularF90, inout vec3 singleScatter, inout vec3 multiScatter ) {
#endif
	#ifdef USE_IRIDESCENCE
		vec3 Fr = mix( specularColor, iridescenceF0, iridescence );
	#else
		vec3 Fr = specularColor;
	#endif
	vec3 FssEss = Fr * fab.x + specularF90 * fab.y;
	float Ess = fab.x + fab.y;
	float Ems = 1.0 - Ess;
	vec3 Favg = Fr + ( 1.0 - Fr ) * 0.047619;	vec3 Fms = FssEss * Favg / ( 1.0 - Ems * Favg );
	singleScatter += FssEss;
	multiScatter += Fms * Ems;
}
#if NUM_RECT_AREA_LIGHTS > 0
	void RE_Direct_RectArea_Physical( const in RectAreaLight rectAreaLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
		vec3 normal = geometryNormal;
		vec3 viewDir = geometryViewDir;
		vec3 position = geometryPosition;
		vec3 lightPos = rectAreaLight.position;
		vec3 halfWidth = rectAreaLight.halfWidth;
		vec3 halfHeight = rectAreaLight.halfHeight;
		vec3 lightColor = rectAreaLight.color;
		float roughness = material.roughness;
		vec3 rectCoords[ 4 ];
		rectCoords[ 0 ] = lightPos + halfWidth - halfHeight;		rectCoords[ 1 ] = lightPos - halfWidth - halfHeight;
		rectCoords[ 2 ] = lightPos - halfWidth + halfHeight;
		rectCoords[ 3 ] = lightPos + halfWidth + halfHeight;
		vec2 uv = LTC_Uv( normal, viewDir, roughness );
		vec4 t1 = texture2D( ltc_1, uv );
		vec4 t2 = texture2D( ltc_2, uv );
		mat3 mInv = mat3(
			vec3( t1.x, 0, t1.y ),
			vec3(    0, 1,    0 ),
			vec3( t1.z, 0, t1.w )
		);
		vec3 fresnel = ( material.specularColorBlended * t2.x + ( material.specularF90 - material.specularColorBlended ) * t2.y );
		reflectedLight.directSpecular += lightColor * fresnel * LTC_Evaluate( normal, viewDir, position, mInv, rectCoords );
		reflectedLight.directDiffuse += lightColor * material.diffuseContribution * LTC_Evaluate( normal, viewDir, position, mat3( 1.0 ), rectCoords );
		#ifdef USE_CLEARCOAT
			vec3 Ncc = geometryClearcoatNormal;
			vec2 uvClearcoat = LTC_Uv( Ncc, viewDir, material.clearcoatRoughness );
			vec4 t1Clearcoat = texture2D( ltc_1, uvClearcoat );
			vec4 t2Clearcoat = texture2D( ltc_2, uvClearcoat );
			mat3 mInvClearcoat = mat3(
				vec3( t1Clearcoat.x, 0, t1Clearcoat.y ),
				vec3(             0, 1,             0 ),
				vec3( t1Clearcoat.z, 0, t1Clearcoat.w )
			);
			vec3 fresnelClearcoat = material.clearcoatF0 * t2Clearcoat.x + ( material.clearcoatF90 - material.clearcoatF0 ) * t2Clearcoat.y;
			clearcoatSpecularDirect += lightColor * fresnelClearcoat * LTC_Evaluate( Ncc, viewDir, position, mInvClearcoat, rectCoords );
		#endif
	}
#endif
void RE_Direct_Physical( const in IncidentLight directLight, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
	float dotNL = saturate( dot( geometryNormal, directLight.direction ) );
	vec3 irradiance = dotNL * directLight.color;
	#ifdef USE_CLEARCOAT
		float dotNLcc = saturate( dot( geometryClearcoatNormal, directLight.direction ) );
		vec3 ccIrradiance = dotNLcc * directLight.color;
		clearcoatSpecularDirect += ccIrradiance * BRDF_GGX_Clearcoat( directLight.direction, geometryViewDir, geometryClearcoatNormal, material );
	#endif
	#ifdef USE_SHEEN
 
 		sheenSpecularDirect += irradiance * BRDF_Sheen( directLight.direction, geometryViewDir, geometryNormal, material.sheenColor, material.sheenRoughness );
 
 		float sheenAlbedoV = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
 		float sheenAlbedoL = IBLSheenBRDF( geometryNormal, directLight.direction, material.sheenRoughness );
 
 		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * max( sheenAlbedoV, sheenAlbedoL );
 
 		irradiance *= sheenEnergyComp;
 
 	#endif
	vec3 specularBRDF = BRDF_GGX( directLight.direction, geometryViewDir, geometryNormal, material );
	#ifdef USE_RETROREFLECTION
		vec3 retroViewDir = reflect( - geometryViewDir, geometryNormal );
		vec3 retroSpecularBRDF = BRDF_GGX( directLight.direction, retroViewDir, geometryNormal, material );
		specularBRDF = mix( specularBRDF, retroSpecularBRDF, saturate( material.retroreflectivity ) );
	#endif
	reflectedLight.directSpecular += irradiance * specularBRDF * material.multiScatteringCompensation;
	vec3 halfDir = normalize( directLight.direction + geometryViewDir );
	float dotVH = saturate( dot( geometryViewDir, halfDir ) );
	vec3 F = F_Schlick( material.specularColor, material.specularF90, dotVH );
	#ifdef USE_RETROREFLECTION
		vec3 retroHalfDir = normalize( directLight.direction + retroViewDir );
		float dotRetroVH = saturate( dot( retroViewDir, retroHalfDir ) );
		vec3 retroF = F_Schlick( material.specularColor, material.specularF90, dotRetroVH );
		F = mix( F, retroF, saturate( material.retroreflectivity ) );
	#endif
	#ifdef USE_DIFFUSE_ROUGHNESS
		vec3 diffuseBRDF = BRDF_EON( directLight.direction, geometryViewDir, geometryNormal, material.diffuseColor, material.diffuseRoughness ) * ( 1.0 - material.metalness );
	#else
		vec3 diffuseBRDF = BRDF_Lambert( material.diffuseContribution );
	#endif
	reflectedLight.directDiffuse += irradiance * diffuseBRDF * ( 1.0 - F );
}
void RE_IndirectDiffuse_Physical( const in vec3 irradiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight ) {
	vec3 singleScattering = vec3( 0.0 );
	vec3 multiScattering = vec3( 0.0 );
	#ifdef USE_IRIDESCENCE
		computeMultiscatteringIridescence( material.dfg, material.specularColor, material.specularF90, material.iridescence, material.iridescenceF0Dielectric, singleScattering, multiScattering );
	#else
		computeMultiscattering( material.dfg, material.specularColor, material.specularF90, singleScattering, multiScattering );
	#endif
	#ifdef USE_DIFFUSE_ROUGHNESS
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		vec3 diffuseAlbedo = EON_DirectionalAlbedo( material.diffuseColor, material.diffuseRoughness, dotNV ) * ( 1.0 - material.metalness );
		vec3 diffuse = irradiance * RECIPROCAL_PI * diffuseAlbedo * ( 1.0 - singleScattering - multiScattering );
	#else
		vec3 diffuse = irradiance * BRDF_Lambert( material.diffuseContribution ) * ( 1.0 - singleScattering - multiScattering );
	#endif
	#ifdef USE_SHEEN
		float sheenAlbedo = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
		sheenSpecularIndirect += irradiance * material.sheenColor * sheenAlbedo * RECIPROCAL_PI;
		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * sheenAlbedo;
		diffuse *= sheenEnergyComp;
	#endif
	reflectedLight.indirectDiffuse += diffuse;
}
void RE_IndirectSpecular_Physical( const in vec3 radiance, const in vec3 irradiance, const in vec3 clearcoatRadiance, const in vec3 geometryPosition, const in vec3 geometryNormal, const in vec3 geometryViewDir, const in vec3 geometryClearcoatNormal, const in PhysicalMaterial material, inout ReflectedLight reflectedLight) {
	#ifdef USE_CLEARCOAT
		clearcoatSpecularIndirect += clearcoatRadiance * EnvironmentBRDF( geometryClearcoatNormal, geometryViewDir, material.clearcoatF0, material.clearcoatF90, material.clearcoatRoughness );
	#endif
	#ifdef USE_SHEEN
		sheenSpecularIndirect += irradiance * material.sheenColor * IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness ) * RECIPROCAL_PI;
 	#endif
	vec3 singleScatteringDielectric = vec3( 0.0 );
	vec3 multiScatteringDielectric = vec3( 0.0 );
	vec3 singleScatteringMetallic = vec3( 0.0 );
	vec3 multiScatteringMetallic = vec3( 0.0 );
	#ifdef USE_IRIDESCENCE
		computeMultiscatteringIridescence( material.dfg, material.specularColor, material.specularF90, material.iridescence, material.iridescenceF0Dielectric, singleScatteringDielectric, multiScatteringDielectric );
		computeMultiscatteringIridescence( material.dfg, material.diffuseColor, material.specularF90, material.iridescence, material.iridescenceF0Metallic, singleScatteringMetallic, multiScatteringMetallic );
	#else
		computeMultiscattering( material.dfg, material.specularColor, material.specularF90, singleScatteringDielectric, multiScatteringDielectric );
		computeMultiscattering( material.dfg, material.diffuseColor, material.specularF90, singleScatteringMetallic, multiScatteringMetallic );
	#endif
	vec3 singleScattering = mix( singleScatteringDielectric, singleScatteringMetallic, material.metalness );
	vec3 multiScattering = mix( multiScatteringDielectric, multiScatteringMetallic, material.metalness );
	vec3 totalScatteringDielectric = singleScatteringDielectric + multiScatteringDielectric;
	#ifdef USE_DIFFUSE_ROUGHNESS
		float dotNV = saturate( dot( geometryNormal, geometryViewDir ) );
		vec3 diffuse = EON_DirectionalAlbedo( material.diffuseColor, material.diffuseRoughness, dotNV ) * ( 1.0 - material.metalness ) * ( 1.0 - totalScatteringDielectric );
	#else
		vec3 diffuse = material.diffuseContribution * ( 1.0 - totalScatteringDielectric );
	#endif
	vec3 cosineWeightedIrradiance = irradiance * RECIPROCAL_PI;
	vec3 indirectSpecular = radiance * singleScattering;
	indirectSpecular += multiScattering * cosineWeightedIrradiance;
	vec3 indirectDiffuse = diffuse * cosineWeightedIrradiance;
	#ifdef USE_SHEEN
		float sheenAlbedo = IBLSheenBRDF( geometryNormal, geometryViewDir, material.sheenRoughness );
		float sheenEnergyComp = 1.0 - max3( material.sheenColor ) * sheenAlbedo;
		indirectSpecular *= sheenEnergyComp;
		indirectDiffuse *= sheenEnergyComp;
	#endif
	reflectedLight.indirectSpecular += indirectSpecular;
	reflectedLight.indirectDiffuse += indirectDiffuse;
}
#define RE_Direct				RE_Direct_Physical
#define RE_Direct_RectArea		RE_Direct_RectArea_Physical
#define RE_IndirectDiffuse		RE_IndirectDiffuse_Physical
#define RE_IndirectSpecular		RE_IndirectSpecular_Physical
float computeSpecularOcclusion( const in float dotNV, const in float ambientOcclusion, const in float roughness ) {
	return saturate( pow( dotNV + ambientOcclusion, exp2( - 16.0 * roughness - 1.0 ) ) - 1.0 + ambientOcclusion );
}`,JE=`
vec3 geometryPosition = - vViewPosition;
vec3 geometryNormal = normal;
vec3 geometryViewDir = ( isOrthographic ) ? vec3( 0, 0, 1 ) : normalize( vViewPosition );
vec3 geometryClearcoatNormal = vec3( 0.0 );
#ifdef USE_CLEARCOAT
	geometryClearcoatNormal = clearcoatNormal;
#endif
#ifdef USE_IRIDESCENCE
	float dotNVi = saturate( dot( normal, geometryViewDir ) );
	if ( material.iridescenceThickness == 0.0 ) {
		material.iridescence = 0.0;
	} else {
		material.iridescence = saturate( material.iridescence );
	}
	if ( material.iridescence > 0.0 ) {
		vec3 iridescenceFresnelDielectric = evalIridescence( 1.0, material.iridescenceIOR, dotNVi, material.iridescenceThickness, material.specularColor );
		vec3 iridescenceFresnelMetallic = evalIridescence( 1.0, material.iridescenceIOR, dotNVi, material.iridescenceThickness, material.diffuseColor );
		material.iridescenceFresnel = mix( iridescenceFresnelDielectric, iridescenceFresnelMetallic, material.metalness );
		material.iridescenceF0Dielectric = Schlick_to_F0( iridescenceFresnelDielectric, 1.0, dotNVi );
		material.iridescenceF0Metallic = Schlick_to_F0( iridescenceFresnelMetallic, 1.0, dotNVi );
	}
#endif
#ifdef STANDARD
	float dotNVms = saturate( dot( geometryNormal, geometryViewDir ) );
	material.dfg = texture2D( dfgLUT, vec2( material.roughness, dotNVms ) ).rg;
	#if ( NUM_SUN_LIGHTS > 0 || NUM_DIR_LIGHTS > 0 || NUM_POINT_LIGHTS > 0 || NUM_SPOT_LIGHTS > 0 )
		float EssMs = material.dfg.x + material.dfg.y;
		material.multiScatteringCompensation = 1.0 + material.specularColorBlended * ( 1.0 / EssMs - 1.0 );
	#endif
#endif
IncidentLight directLight;
#if ( NUM_POINT_LIGHTS > 0 ) && defined( RE_Direct )
	PointLight pointLight;
	#if defined( USE_SHADOWMAP ) && NUM_POINT_LIGHT_SHADOWS > 0
	PointLightShadow pointLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_POINT_LIGHTS; i ++ ) {
		pointLight = pointLights[ i ];
		getPointLightInfo( pointLight, geometryPosition, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_POINT_LIGHT_SHADOWS ) && ( defined( SHADOWMAP_TYPE_PCF ) || defined( SHADOWMAP_TYPE_BASIC ) )
		pointLightShadow = pointLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getPointShadow( pointShadowMap[ i ], pointLightShadow.shadowMapSize, pointLightShadow.shadowIntensity, pointLightShadow.shadowBias, pointLightShadow.shadowRadius, vPointShadowCoord[ i ], pointLightShadow.shadowCameraNear, pointLightShadow.shadowCameraFar ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_SPOT_LIGHTS > 0 ) && defined( RE_Direct )
	SpotLight spotLight;
	vec4 spotColor;
	vec3 spotLightCoord;
	bool inSpotLightMap;
	#if defined( USE_SHADOWMAP ) && NUM_SPOT_LIGHT_SHADOWS > 0
	SpotLightShadow spotLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHTS; i ++ ) {
		spotLight = spotLights[ i ];
		getSpotLightInfo( spotLight, geometryPosition, directLight );
		#if ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS )
		#define SPOT_LIGHT_MAP_INDEX UNROLLED_LOOP_INDEX
		#elif ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
		#define SPOT_LIGHT_MAP_INDEX NUM_SPOT_LIGHT_MAPS
		#else
		#define SPOT_LIGHT_MAP_INDEX ( UNROLLED_LOOP_INDEX - NUM_SPOT_LIGHT_SHADOWS + NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS )
		#endif
		#if ( SPOT_LIGHT_MAP_INDEX < NUM_SPOT_LIGHT_MAPS )
			spotLightCoord = vSpotLightCoord[ i ].xyz / vSpotLightCoord[ i ].w;
			inSpotLightMap = all( lessThan( abs( spotLightCoord * 2. - 1. ), vec3( 1.0 ) ) );
			spotColor = texture2D( spotLightMap[ SPOT_LIGHT_MAP_INDEX ], spotLightCoord.xy );
			directLight.color = inSpotLightMap ? directLight.color * spotColor.rgb : directLight.color;
		#endif
		#undef SPOT_LIGHT_MAP_INDEX
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
		spotLightShadow = spotLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getShadow( spotShadowMap[ i ], spotLightShadow.shadowMapSize, spotLightShadow.shadowIntensity, spotLightShadow.shadowBias, spotLightShadow.shadowRadius, vSpotLightCoord[ i ] ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_SUN_LIGHTS > 0 ) && defined( RE_Direct )
	SunLight sunLight;
	#if defined( USE_SHADOWMAP ) && NUM_SUN_LIGHT_SHADOWS > 0
	SunLightShadow sunLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SUN_LIGHTS; i ++ ) {
		sunLight = sunLights[ i ];
		getSunLightInfo( sunLight, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_SUN_LIGHT_SHADOWS )
		sunLightShadow = sunLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getSunShadow( sunShadowMap[ i ], sunLightShadow, UNROLLED_LOOP_INDEX ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_DIR_LIGHTS > 0 ) && defined( RE_Direct )
	DirectionalLight directionalLight;
	#if defined( USE_SHADOWMAP ) && NUM_DIR_LIGHT_SHADOWS > 0
	DirectionalLightShadow directionalLightShadow;
	#endif
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_DIR_LIGHTS; i ++ ) {
		directionalLight = directionalLights[ i ];
		getDirectionalLightInfo( directionalLight, directLight );
		#if defined( USE_SHADOWMAP ) && ( UNROLLED_LOOP_INDEX < NUM_DIR_LIGHT_SHADOWS )
		directionalLightShadow = directionalLightShadows[ i ];
		directLight.color *= ( directLight.visible && receiveShadow ) ? getShadow( directionalShadowMap[ i ], directionalLightShadow.shadowMapSize, directionalLightShadow.shadowIntensity, directionalLightShadow.shadowBias, directionalLightShadow.shadowRadius, vDirectionalShadowCoord[ i ] ) : 1.0;
		#endif
		RE_Direct( directLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if ( NUM_RECT_AREA_LIGHTS > 0 ) && defined( RE_Direct_RectArea )
	RectAreaLight rectAreaLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_RECT_AREA_LIGHTS; i ++ ) {
		rectAreaLight = rectAreaLights[ i ];
		RE_Direct_RectArea( rectAreaLight, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
	}
	#pragma unroll_loop_end
#endif
#if defined( RE_IndirectDiffuse )
	vec3 iblIrradiance = vec3( 0.0 );
	vec3 irradiance = getAmbientLightIrradiance( ambientLightColor );
	#if defined( USE_LIGHT_PROBES )
		irradiance += getLightProbeIrradiance( lightProbe, geometryNormal );
	#endif
	#if ( NUM_HEMI_LIGHTS > 0 )
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_HEMI_LIGHTS; i ++ ) {
			irradiance += getHemisphereLightIrradiance( hemisphereLights[ i ], geometryNormal );
		}
		#pragma unroll_loop_end
	#endif
	#if NUM_LIGHT_PROBE_GRIDS > 0
		vec3 probeWorldPos = ( ( vec4( geometryPosition, 1.0 ) - viewMatrix[ 3 ] ) * viewMatrix ).xyz;
		vec3 probeWorldNormal = transformNormalByInverseViewMatrix( geometryNormal, viewMatrix );
		int probeGrid = - 1;
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_LIGHT_PROBE_GRIDS; i ++ ) {
			if ( isInsideLightProbeGrid( probeWorldPos, probeWorldNormal, probesMin[ i ], probesMax[ i ], probesResolution[ i ] ) ) probeGrid = UNROLLED_LOOP_INDEX;
		}
		#pragma unroll_loop_end
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_LIGHT_PROBE_GRIDS; i ++ ) {
			if ( probeGrid == UNROLLED_LOOP_INDEX ) irradiance += getLightProbeGridIrradiance( probesSH[ i ], probesMin[ i ], probesMax[ i ], probesResolution[ i ], probeWorldPos, probeWorldNormal );
		}
		#pragma unroll_loop_end
	#endif
#endif
#if defined( RE_IndirectSpecular )
	vec3 radiance = vec3( 0.0 );
	vec3 clearcoatRadiance = vec3( 0.0 );
#endif`,jE=`#if defined( RE_IndirectDiffuse )
	#ifdef USE_LIGHTMAP
		vec4 lightMapTexel = texture2D( lightMap, vLightMapUv );
		vec3 lightMapIrradiance = lightMapTexel.rgb * lightMapIntensity;
		irradiance += lightMapIrradiance;
	#endif
	#if defined( USE_ENVMAP ) && defined( ENVMAP_TYPE_PMREM )
		#if defined( STANDARD ) || defined( LAMBERT ) || defined( PHONG )
			iblIrradiance += getIBLIrradiance( geometryNormal );
		#endif
	#endif
#endif
#if defined( USE_ENVMAP ) && defined( RE_IndirectSpecular )
	#ifdef USE_ANISOTROPY
		vec3 iblRadiance = getIBLAnisotropyRadiance( geometryViewDir, geometryNormal, material.roughness, material.anisotropyB, material.anisotropy );
	#else
		vec3 iblRadiance = getIBLRadiance( geometryViewDir, geometryNormal, material.roughness );
	#endif
	#ifdef USE_RETROREFLECTION
		#ifdef USE_ANISOTROPY
			vec3 retroIBLRadiance = getIBLAnisotropyRetroRadiance( geometryViewDir, geometryNormal, material.roughness, material.anisotropyB, material.anisotropy );
		#else
			vec3 retroIBLRadiance = getIBLRetroRadiance( geometryViewDir, geometryNormal, material.roughness );
		#endif
		iblRadiance = mix( iblRadiance, retroIBLRadiance, saturate( material.retroreflectivity ) );
	#endif
	radiance += iblRadiance;
	#ifdef USE_CLEARCOAT
		clearcoatRadiance += getIBLRadiance( geometryViewDir, geometryClearcoatNormal, material.clearcoatRoughness );
	#endif
#endif`,QE=`#if defined( RE_IndirectDiffuse )
	#if defined( LAMBERT ) || defined( PHONG )
		irradiance += iblIrradiance;
	#endif
	RE_IndirectDiffuse( irradiance, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
#endif
#if defined( RE_IndirectSpecular )
	RE_IndirectSpecular( radiance, iblIrradiance, clearcoatRadiance, geometryPosition, geometryNormal, geometryViewDir, geometryClearcoatNormal, material, reflectedLight );
#endif`,ew=`#if NUM_LIGHT_PROBE_GRIDS > 0
uniform highp sampler3D probesSH[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesMin[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesMax[ NUM_LIGHT_PROBE_GRIDS ];
uniform vec3 probesResolution[ NUM_LIGHT_PROBE_GRIDS ];
bool isInsideLightProbeGrid( vec3 worldPos, vec3 worldNormal, vec3 probesMin, vec3 probesMax, vec3 probesResolution ) {
	vec3 spacing = ( probesMax - probesMin ) / probesResolution;
	vec3 samplePos = worldPos + worldNormal * spacing * 0.5;
	vec3 margin = spacing * 0.01;
	return all( greaterThanEqual( samplePos, probesMin - margin ) ) && all( lessThanEqual( samplePos, probesMax + margin ) );
}
vec3 getLightProbeGridIrradiance( highp sampler3D probesSH, vec3 probesMin, vec3 probesMax, vec3 probesResolution, vec3 worldPos, vec3 worldNormal ) {
	vec3 res = probesResolution;
	vec3 gridRange = probesMax - probesMin;
	vec3 probeSpacing = gridRange / res;
	vec3 samplePos = worldPos + worldNormal * probeSpacing * 0.5;
	vec3 uvw = clamp( ( samplePos - probesMin ) / gridRange, 0.5 / res, 1.0 - 0.5 / res );
	float nz          = res.z;
	float paddedSlices = nz + 2.0;
	float atlasDepth  = 7.0 * paddedSlices;
	float uvZBase     = uvw.z * nz + 1.0;
	vec4 s0 = texture( probesSH, vec3( uvw.xy, ( uvZBase                       ) / atlasDepth ) );
	vec4 s1 = texture( probesSH, vec3( uvw.xy, ( uvZBase +       paddedSlices   ) / atlasDepth ) );
	vec4 s2 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 2.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s3 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 3.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s4 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 4.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s5 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 5.0 * paddedSlices   ) / atlasDepth ) );
	vec4 s6 = texture( probesSH, vec3( uvw.xy, ( uvZBase + 6.0 * paddedSlices   ) / atlasDepth ) );
	vec3 c0 = s0.xyz;
	vec3 c1 = vec3( s0.w, s1.xy );
	vec3 c2 = vec3( s1.zw, s2.x );
	vec3 c3 = s2.yzw;
	vec3 c4 = s3.xyz;
	vec3 c5 = vec3( s3.w, s4.xy );
	vec3 c6 = vec3( s4.zw, s5.x );
	vec3 c7 = s5.yzw;
	vec3 c8 = s6.xyz;
	float x = worldNormal.x, y = worldNormal.y, z = worldNormal.z;
	vec3 result = c0 * 0.886227;
	result += c1 * 2.0 * 0.511664 * y;
	result += c2 * 2.0 * 0.511664 * z;
	result += c3 * 2.0 * 0.511664 * x;
	result += c4 * 2.0 * 0.429043 * x * y;
	result += c5 * 2.0 * 0.429043 * y * z;
	result += c6 * ( 0.743125 * z * z - 0.247708 );
	result += c7 * 2.0 * 0.429043 * x * z;
	result += c8 * 0.429043 * ( x * x - y * y );
	return max( result, vec3( 0.0 ) );
}
#endif`,tw=`#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
	gl_FragDepth = vIsPerspective == 0.0 ? gl_FragCoord.z : log2( vFragDepth ) * logDepthBufFC * 0.5;
#endif`,nw=`#if defined( USE_LOGARITHMIC_DEPTH_BUFFER )
	uniform float logDepthBufFC;
	varying float vFragDepth;
	varying float vIsPerspective;
#endif`,iw=`#ifdef USE_LOGARITHMIC_DEPTH_BUFFER
	varying float vFragDepth;
	varying float vIsPerspective;
#endif`,rw=`#ifdef USE_LOGARITHMIC_DEPTH_BUFFER
	vFragDepth = 1.0 + gl_Position.w;
	vIsPerspective = float( isPerspectiveMatrix( projectionMatrix ) );
#endif`,sw=`#ifdef USE_MAP
	vec4 sampledDiffuseColor = texture2D( map, vMapUv );
	#ifdef DECODE_VIDEO_TEXTURE
		sampledDiffuseColor = sRGBTransferEOTF( sampledDiffuseColor );
	#endif
	diffuseColor *= sampledDiffuseColor;
#endif`,ow=`#ifdef USE_MAP
	uniform sampler2D map;
#endif`,aw=`#if defined( USE_MAP ) || defined( USE_ALPHAMAP )
	#if defined( USE_POINTS_UV )
		vec2 uv = vUv;
	#else
		vec2 uv = ( uvTransform * vec3( gl_PointCoord.x, 1.0 - gl_PointCoord.y, 1 ) ).xy;
	#endif
#endif
#ifdef USE_MAP
	diffuseColor *= texture2D( map, uv );
#endif
#ifdef USE_ALPHAMAP
	diffuseColor.a *= texture2D( alphaMap, uv ).g;
#endif`,lw=`#if defined( USE_POINTS_UV )
	varying vec2 vUv;
#else
	#if defined( USE_MAP ) || defined( USE_ALPHAMAP )
		uniform mat3 uvTransform;
	#endif
#endif
#ifdef USE_MAP
	uniform sampler2D map;
#endif
#ifdef USE_ALPHAMAP
	uniform sampler2D alphaMap;
#endif`,cw=`float metalnessFactor = metalness;
#ifdef USE_METALNESSMAP
	vec4 texelMetalness = texture2D( metalnessMap, vMetalnessMapUv );
	metalnessFactor *= texelMetalness.b;
#endif`,uw=`#ifdef USE_METALNESSMAP
	uniform sampler2D metalnessMap;
#endif`,hw=`#ifdef USE_INSTANCING_MORPH
	float morphTargetInfluences[ MORPHTARGETS_COUNT ];
	float morphTargetBaseInfluence = texelFetch( morphTexture, ivec2( 0, gl_InstanceID ), 0 ).r;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		morphTargetInfluences[i] =  texelFetch( morphTexture, ivec2( i + 1, gl_InstanceID ), 0 ).r;
	}
#endif`,fw=`#if defined( USE_MORPHCOLORS )
	#if defined( USE_COLOR_ALPHA )
		vColor *= morphTargetBaseInfluence;
	#elif defined( USE_COLOR )
		vColor.rgb *= morphTargetBaseInfluence;
	#endif
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		#if defined( USE_COLOR_ALPHA )
			if ( morphTargetInfluences[ i ] != 0.0 ) vColor += getMorph( gl_VertexID, i, 2 ) * morphTargetInfluences[ i ];
		#elif defined( USE_COLOR )
			if ( morphTargetInfluences[ i ] != 0.0 ) vColor.rgb += getMorph( gl_VertexID, i, 2 ).rgb * morphTargetInfluences[ i ];
		#endif
	}
#endif`,dw=`#ifdef USE_MORPHNORMALS
	objectNormal *= morphTargetBaseInfluence;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		if ( morphTargetInfluences[ i ] != 0.0 ) objectNormal += getMorph( gl_VertexID, i, 1 ).xyz * morphTargetInfluences[ i ];
	}
#endif`,pw=`#ifdef USE_MORPHTARGETS
	#ifndef USE_INSTANCING_MORPH
		uniform float morphTargetBaseInfluence;
		uniform float morphTargetInfluences[ MORPHTARGETS_COUNT ];
	#endif
	uniform sampler2DArray morphTargetsTexture;
	uniform ivec2 morphTargetsTextureSize;
	vec4 getMorph( const in int vertexIndex, const in int morphTargetIndex, const in int offset ) {
		int texelIndex = vertexIndex * MORPHTARGETS_TEXTURE_STRIDE + offset;
		int y = texelIndex / morphTargetsTextureSize.x;
		int x = texelIndex - y * morphTargetsTextureSize.x;
		ivec3 morphUV = ivec3( x, y, morphTargetIndex );
		return texelFetch( morphTargetsTexture, morphUV, 0 );
	}
#endif`,mw=`#ifdef USE_MORPHTARGETS
	transformed *= morphTargetBaseInfluence;
	for ( int i = 0; i < MORPHTARGETS_COUNT; i ++ ) {
		if ( morphTargetInfluences[ i ] != 0.0 ) transformed += getMorph( gl_VertexID, i, 0 ).xyz * morphTargetInfluences[ i ];
	}
#endif`,gw=`float faceDirection = gl_FrontFacing ? 1.0 : - 1.0;
#ifdef FLAT_SHADED
	vec3 fdx = dFdx( vViewPosition );
	vec3 fdy = dFdy( vViewPosition );
	vec3 normal = normalize( cross( fdx, fdy ) );
#else
	vec3 normal = normalize( vNormal );
	#ifdef DOUBLE_SIDED
		normal *= faceDirection;
	#endif
#endif
#if defined( USE_NORMALMAP_TANGENTSPACE ) || defined( USE_CLEARCOAT_NORMALMAP ) || defined( USE_ANISOTROPY )
	#ifdef USE_TANGENT
		mat3 tbn = mat3( normalize( vTangent ), normalize( vBitangent ), normal );
	#else
		mat3 tbn = getTangentFrame( - vViewPosition, normal,
		#if defined( USE_NORMALMAP )
			vNormalMapUv
		#elif defined( USE_CLEARCOAT_NORMALMAP )
			vClearcoatNormalMapUv
		#else
			vUv
		#endif
		);
	#endif
	#ifdef DOUBLE_SIDED
		tbn[0] *= faceDirection;
		tbn[1] *= faceDirection;
	#endif
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	#ifdef USE_TANGENT
		mat3 tbn2 = mat3( normalize( vTangent ), normalize( vBitangent ), normal );
	#else
		mat3 tbn2 = getTangentFrame( - vViewPosition, normal, vClearcoatNormalMapUv );
	#endif
	#ifdef DOUBLE_SIDED
		tbn2[0] *= faceDirection;
		tbn2[1] *= faceDirection;
	#endif
#endif
vec3 nonPerturbedNormal = normal;`,_w=`#ifdef USE_NORMALMAP_OBJECTSPACE
	normal = texture2D( normalMap, vNormalMapUv ).xyz * 2.0 - 1.0;
	#ifdef FLIP_SIDED
		normal = - normal;
	#endif
	#ifdef DOUBLE_SIDED
		normal = normal * faceDirection;
	#endif
	normal = normalize( normalMatrix * normal );
#elif defined( USE_NORMALMAP_TANGENTSPACE )
	vec3 mapN = texture2D( normalMap, vNormalMapUv ).xyz * 2.0 - 1.0;
	#if defined( USE_PACKED_NORMALMAP )
		mapN = vec3( mapN.xy, sqrt( saturate( 1.0 - dot( mapN.xy, mapN.xy ) ) ) );
	#endif
	mapN.xy *= normalScale;
	normal = normalize( tbn * mapN );
#elif defined( USE_BUMPMAP )
	normal = perturbNormalArb( - vViewPosition, normal, dHdxy_fwd(), faceDirection );
#endif`,vw=`#ifndef FLAT_SHADED
	varying vec3 vNormal;
	#ifdef USE_TANGENT
		varying vec3 vTangent;
		varying vec3 vBitangent;
	#endif
#endif`,xw=`#ifndef FLAT_SHADED
	varying vec3 vNormal;
	#ifdef USE_TANGENT
		varying vec3 vTangent;
		varying vec3 vBitangent;
	#endif
#endif`,yw=`#ifndef FLAT_SHADED
	vNormal = normalize( transformedNormal );
	#ifdef USE_TANGENT
		vTangent = normalize( transformedTangent );
		vBitangent = normalize( cross( vNormal, vTangent ) * tangent.w );
		#ifdef FLIP_SIDED
			vBitangent = - vBitangent;
		#endif
	#endif
#endif`,Sw=`#ifdef USE_NORMALMAP
	uniform sampler2D normalMap;
	uniform vec2 normalScale;
#endif
#ifdef USE_NORMALMAP_OBJECTSPACE
	uniform mat3 normalMatrix;
#endif
#if ! defined ( USE_TANGENT ) && ( defined ( USE_NORMALMAP_TANGENTSPACE ) || defined ( USE_CLEARCOAT_NORMALMAP ) || defined( USE_ANISOTROPY ) )
	mat3 getTangentFrame( vec3 eye_pos, vec3 surf_norm, vec2 uv ) {
		vec3 q0 = dFdx( eye_pos.xyz );
		vec3 q1 = dFdy( eye_pos.xyz );
		vec2 st0 = dFdx( uv.st );
		vec2 st1 = dFdy( uv.st );
		vec3 N = surf_norm;
		vec3 q1perp = cross( q1, N );
		vec3 q0perp = cross( N, q0 );
		vec3 T = q1perp * st0.x + q0perp * st1.x;
		vec3 B = q1perp * st0.y + q0perp * st1.y;
		float det = max( dot( T, T ), dot( B, B ) );
		float scale = ( det == 0.0 ) ? 0.0 : inversesqrt( det );
		return mat3( T * scale, B * scale, N );
	}
#endif`,Mw=`#ifdef USE_CLEARCOAT
	vec3 clearcoatNormal = nonPerturbedNormal;
#endif`,bw=`#ifdef USE_CLEARCOAT_NORMALMAP
	vec3 clearcoatMapN = texture2D( clearcoatNormalMap, vClearcoatNormalMapUv ).xyz * 2.0 - 1.0;
	clearcoatMapN.xy *= clearcoatNormalScale;
	clearcoatNormal = normalize( tbn2 * clearcoatMapN );
#endif`,Ew=`#ifdef USE_CLEARCOATMAP
	uniform sampler2D clearcoatMap;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	uniform sampler2D clearcoatNormalMap;
	uniform vec2 clearcoatNormalScale;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	uniform sampler2D clearcoatRoughnessMap;
#endif`,ww=`#ifdef USE_IRIDESCENCEMAP
	uniform sampler2D iridescenceMap;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	uniform sampler2D iridescenceThicknessMap;
#endif`,Aw=`#ifdef OPAQUE
diffuseColor.a = 1.0;
#endif
#ifdef USE_TRANSMISSION
diffuseColor.a *= material.transmissionAlpha;
#endif
gl_FragColor = vec4( outgoingLight, diffuseColor.a );`,Tw=`vec3 packNormalToRGB( const in vec3 normal ) {
	return normalize( normal ) * 0.5 + 0.5;
}
vec3 unpackRGBToNormal( const in vec3 rgb ) {
	return 2.0 * rgb.xyz - 1.0;
}
const float PackUpscale = 256. / 255.;const float UnpackDownscale = 255. / 256.;const float ShiftRight8 = 1. / 256.;
const float Inv255 = 1. / 255.;
const vec4 PackFactors = vec4( 1.0, 256.0, 256.0 * 256.0, 256.0 * 256.0 * 256.0 );
const vec2 UnpackFactors2 = vec2( UnpackDownscale, 1.0 / PackFactors.g );
const vec3 UnpackFactors3 = vec3( UnpackDownscale / PackFactors.rg, 1.0 / PackFactors.b );
const vec4 UnpackFactors4 = vec4( UnpackDownscale / PackFactors.rgb, 1.0 / PackFactors.a );
vec4 packDepthToRGBA( const in float v ) {
	if( v <= 0.0 )
		return vec4( 0., 0., 0., 0. );
	if( v >= 1.0 )
		return vec4( 1., 1., 1., 1. );
	float vuf;
	float af = modf( v * PackFactors.a, vuf );
	float bf = modf( vuf * ShiftRight8, vuf );
	float gf = modf( vuf * ShiftRight8, vuf );
	return vec4( vuf * Inv255, gf * PackUpscale, bf * PackUpscale, af );
}
vec3 packDepthToRGB( const in float v ) {
	if( v <= 0.0 )
		return vec3( 0., 0., 0. );
	if( v >= 1.0 )
		return vec3( 1., 1., 1. );
	float vuf;
	float bf = modf( v * PackFactors.b, vuf );
	float gf = modf( vuf * ShiftRight8, vuf );
	return vec3( vuf * Inv255, gf * PackUpscale, bf );
}
vec2 packDepthToRG( const in float v ) {
	if( v <= 0.0 )
		return vec2( 0., 0. );
	if( v >= 1.0 )
		return vec2( 1., 1. );
	float vuf;
	float gf = modf( v * 256., vuf );
	return vec2( vuf * Inv255, gf );
}
float unpackRGBAToDepth( const in vec4 v ) {
	return dot( v, UnpackFactors4 );
}
float unpackRGBToDepth( const in vec3 v ) {
	return dot( v, UnpackFactors3 );
}
float unpackRGToDepth( const in vec2 v ) {
	return v.r * UnpackFactors2.r + v.g * UnpackFactors2.g;
}
vec4 pack2HalfToRGBA( const in vec2 v ) {
	vec4 r = vec4( v.x, fract( v.x * 255.0 ), v.y, fract( v.y * 255.0 ) );
	return vec4( r.x - r.y / 255.0, r.y, r.z - r.w / 255.0, r.w );
}
vec2 unpackRGBATo2Half( const in vec4 v ) {
	return vec2( v.x + ( v.y / 255.0 ), v.z + ( v.w / 255.0 ) );
}
float viewZToOrthographicDepth( const in float viewZ, const in float near, const in float far ) {
	return ( viewZ + near ) / ( near - far );
}
float orthographicDepthToViewZ( const in float depth, const in float near, const in float far ) {
	#ifdef USE_REVERSED_DEPTH_BUFFER
	
		return depth * ( far - near ) - far;
	#else
		return depth * ( near - far ) - near;
	#endif
}
float viewZToPerspectiveDepth( const in float viewZ, const in float near, const in float far ) {
	return ( ( near + viewZ ) * far ) / ( ( far - near ) * viewZ );
}
float perspectiveDepthToViewZ( const in float depth, const in float near, const in float far ) {
	
	#ifdef USE_REVERSED_DEPTH_BUFFER
		return ( near * far ) / ( ( near - far ) * depth - near );
	#else
		return ( near * far ) / ( ( far - near ) * depth - far );
	#endif
}`,Rw=`#ifdef PREMULTIPLIED_ALPHA
	gl_FragColor.rgb *= gl_FragColor.a;
#endif`,Cw=`vec4 mvPosition = vec4( transformed, 1.0 );
#ifdef USE_BATCHING
	mvPosition = batchingMatrix * mvPosition;
#endif
#ifdef USE_INSTANCING
	mvPosition = instanceMatrix * mvPosition;
#endif
mvPosition = modelViewMatrix * mvPosition;
gl_Position = projectionMatrix * mvPosition;`,Pw=`#ifdef DITHERING
	gl_FragColor.rgb = dithering( gl_FragColor.rgb );
#endif`,Lw=`#ifdef DITHERING
	vec3 dithering( vec3 color ) {
		float grid_position = rand( gl_FragCoord.xy );
		vec3 dither_shift_RGB = vec3( 0.25 / 255.0, -0.25 / 255.0, 0.25 / 255.0 );
		dither_shift_RGB = mix( 2.0 * dither_shift_RGB, -2.0 * dither_shift_RGB, grid_position );
		return color + dither_shift_RGB;
	}
#endif`,Dw=`float roughnessFactor = roughness;
#ifdef USE_ROUGHNESSMAP
	vec4 texelRoughness = texture2D( roughnessMap, vRoughnessMapUv );
	roughnessFactor *= texelRoughness.g;
#endif`,Iw=`#ifdef USE_ROUGHNESSMAP
	uniform sampler2D roughnessMap;
#endif`,Nw=`#if NUM_SPOT_LIGHT_COORDS > 0
	varying vec4 vSpotLightCoord[ NUM_SPOT_LIGHT_COORDS ];
#endif
#if NUM_SPOT_LIGHT_MAPS > 0
	uniform sampler2D spotLightMap[ NUM_SPOT_LIGHT_MAPS ];
#endif
#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
		#define SUN_LIGHT_CASCADES 2
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow sunShadowMap[ NUM_SUN_LIGHT_SHADOWS ];
		#else
			uniform sampler2D sunShadowMap[ NUM_SUN_LIGHT_SHADOWS ];
		#endif
		uniform mat4 sunShadowMatrix[ NUM_SUN_LIGHT_SHADOWS * SUN_LIGHT_CASCADES ];
		uniform vec4 sunShadowCascade[ NUM_SUN_LIGHT_SHADOWS * SUN_LIGHT_CASCADES ];
		varying vec4 vSunShadowWorldPosition;
		varying vec3 vSunShadowWorldNormal;
		struct SunLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SunLightShadow sunLightShadows[ NUM_SUN_LIGHT_SHADOWS ];
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow directionalShadowMap[ NUM_DIR_LIGHT_SHADOWS ];
		#else
			uniform sampler2D directionalShadowMap[ NUM_DIR_LIGHT_SHADOWS ];
		#endif
		varying vec4 vDirectionalShadowCoord[ NUM_DIR_LIGHT_SHADOWS ];
		struct DirectionalLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform DirectionalLightShadow directionalLightShadows[ NUM_DIR_LIGHT_SHADOWS ];
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform sampler2DShadow spotShadowMap[ NUM_SPOT_LIGHT_SHADOWS ];
		#else
			uniform sampler2D spotShadowMap[ NUM_SPOT_LIGHT_SHADOWS ];
		#endif
		struct SpotLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SpotLightShadow spotLightShadows[ NUM_SPOT_LIGHT_SHADOWS ];
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		#if defined( SHADOWMAP_TYPE_PCF )
			uniform samplerCubeShadow pointShadowMap[ NUM_POINT_LIGHT_SHADOWS ];
		#elif defined( SHADOWMAP_TYPE_BASIC )
			uniform samplerCube pointShadowMap[ NUM_POINT_LIGHT_SHADOWS ];
		#endif
		varying vec4 vPointShadowCoord[ NUM_POINT_LIGHT_SHADOWS ];
		struct PointLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
			float shadowCameraNear;
			float shadowCameraFar;
		};
		uniform PointLightShadow pointLightShadows[ NUM_POINT_LIGHT_SHADOWS ];
	#endif
	#if defined( SHADOWMAP_TYPE_PCF )
		float interleavedGradientNoise( vec2 position ) {
			return fract( 52.9829189 * fract( dot( position, vec2( 0.06711056, 0.00583715 ) ) ) );
		}
		vec2 vogelDiskSample( int sampleIndex, int samplesCount, float phi ) {
			const float goldenAngle = 2.399963229728653;
			float r = sqrt( ( float( sampleIndex ) + 0.5 ) / float( samplesCount ) );
			float theta = float( sampleIndex ) * goldenAngle + phi;
			return vec2( cos( theta ), sin( theta ) ) * r;
		}
	#endif
	#if defined( SHADOWMAP_TYPE_PCF )
		float getShadow( sampler2DShadow shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				vec2 texelSize = vec2( 1.0 ) / shadowMapSize;
				vec2 radius = shadowRadius * texelSize;
				float phi = interleavedGradientNoise( gl_FragCoord.xy ) * PI2;
				shadow = (
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 0, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 1, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 2, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 3, 5, phi ) * radius, shadowCoord.z ) ) +
					texture( shadowMap, vec3( shadowCoord.xy + vogelDiskSample( 4, 5, phi ) * radius, shadowCoord.z ) )
				) * 0.2;
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#elif defined( SHADOWMAP_TYPE_VSM )
		float getShadow( sampler2D shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				vec2 distribution = texture2D( shadowMap, shadowCoord.xy ).rg;
				float mean = distribution.x;
				float variance = distribution.y * distribution.y;
				#ifdef USE_REVERSED_DEPTH_BUFFER
					float hard_shadow = step( mean, shadowCoord.z );
				#else
					float hard_shadow = step( shadowCoord.z, mean );
				#endif
				
				if ( hard_shadow == 1.0 ) {
					shadow = 1.0;
				} else {
					variance = max( variance, 0.0000001 );
					float d = shadowCoord.z - mean;
					float p_max = variance / ( variance + d * d );
					p_max = clamp( ( p_max - 0.3 ) / 0.65, 0.0, 1.0 );
					shadow = max( hard_shadow, p_max );
				}
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#else
		float getShadow( sampler2D shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord ) {
			float shadow = 1.0;
			shadowCoord.xyz /= shadowCoord.w;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				shadowCoord.z -= shadowBias;
			#else
				shadowCoord.z += shadowBias;
			#endif
			bool inFrustum = shadowCoord.x >= 0.0 && shadowCoord.x <= 1.0 && shadowCoord.y >= 0.0 && shadowCoord.y <= 1.0;
			bool frustumTest = inFrustum && shadowCoord.z <= 1.0;
			if ( frustumTest ) {
				float depth = texture2D( shadowMap, shadowCoord.xy ).r;
				#ifdef USE_REVERSED_DEPTH_BUFFER
					shadow = step( depth, shadowCoord.z );
				#else
					shadow = step( shadowCoord.z, depth );
				#endif
			}
			return mix( 1.0, shadow, shadowIntensity );
		}
	#endif
	#if NUM_SUN_LIGHT_SHADOWS > 0
		float getSunShadow(
			#if defined( SHADOWMAP_TYPE_PCF )
				sampler2DShadow shadowMap,
			#else
				sampler2D shadowMap,
			#endif
			SunLightShadow sunLightShadow,
			int shadowIndex
		) {
			vec4 shadowWorldPosition = vec4( vSunShadowWorldPosition.xyz + vSunShadowWorldNormal * sunLightShadow.shadowNormalBias, 1.0 );
			float viewDepth = vSunShadowWorldPosition.w;
			int cascadeOffset = shadowIndex * SUN_LIGHT_CASCADES;
			float shadow = 1.0;
			for ( int i = SUN_LIGHT_CASCADES - 1; i >= 0; i -- ) {
				vec4 cascade = sunShadowCascade[ cascadeOffset + i ];
				if ( viewDepth >= cascade.x && viewDepth < cascade.y ) {
					float cascadeShadow = getShadow(
						shadowMap,
						sunLightShadow.shadowMapSize,
						sunLightShadow.shadowIntensity,
						sunLightShadow.shadowBias,
						sunLightShadow.shadowRadius,
						sunShadowMatrix[ cascadeOffset + i ] * shadowWorldPosition
					);
					shadow = mix( cascadeShadow, shadow, smoothstep( cascade.z, cascade.y, viewDepth ) );
				}
			}
			return shadow;
		}
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
	#if defined( SHADOWMAP_TYPE_PCF )
	float getPointShadow( samplerCubeShadow shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord, float shadowCameraNear, float shadowCameraFar ) {
		float shadow = 1.0;
		vec3 lightToPosition = shadowCoord.xyz;
		vec3 bd3D = normalize( lightToPosition );
		vec3 absVec = abs( lightToPosition );
		float viewSpaceZ = max( max( absVec.x, absVec.y ), absVec.z );
		if ( viewSpaceZ - shadowCameraFar <= 0.0 && viewSpaceZ - shadowCameraNear >= 0.0 ) {
			float lightDistance = length( lightToPosition );
			float depthRange = shadowCameraFar - shadowCameraNear;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				float depthA = - shadowCameraNear / depthRange - shadowBias;
				float depthB = shadowCameraNear * shadowCameraFar / ( depthRange * lightDistance );
			#else
				float depthA = shadowCameraFar / depthRange + shadowBias;
				float depthB = - shadowCameraNear * shadowCameraFar / ( depthRange * lightDistance );
			#endif
			float texelSize = shadowRadius / shadowMapSize.x;
			vec3 absDir = abs( bd3D );
			vec3 tangent = absDir.x > absDir.z ? vec3( 0.0, 1.0, 0.0 ) : vec3( 1.0, 0.0, 0.0 );
			tangent = normalize( cross( bd3D, tangent ) );
			vec3 bitangent = cross( bd3D, tangent );
			float phi = interleavedGradientNoise( gl_FragCoord.xy ) * PI2;
			shadow = 0.0;
			for ( int i = 0; i < 5; i ++ ) {
				vec2 offset = vogelDiskSample( i, 5, phi );
				vec3 direction = bd3D + ( tangent * offset.x + bitangent * offset.y ) * texelSize;
				vec3 absDirection = abs( direction );
				float dp = depthA + depthB / max( max( absDirection.x, absDirection.y ), absDirection.z );
				shadow += texture( shadowMap, vec4( direction, dp ) );
			}
			shadow *= 0.2;
		}
		return mix( 1.0, shadow, shadowIntensity );
	}
	#elif defined( SHADOWMAP_TYPE_BASIC )
	float getPointShadow( samplerCube shadowMap, vec2 shadowMapSize, float shadowIntensity, float shadowBias, float shadowRadius, vec4 shadowCoord, float shadowCameraNear, float shadowCameraFar ) {
		float shadow = 1.0;
		vec3 lightToPosition = shadowCoord.xyz;
		vec3 absVec = abs( lightToPosition );
		float viewSpaceZ = max( max( absVec.x, absVec.y ), absVec.z );
		if ( viewSpaceZ - shadowCameraFar <= 0.0 && viewSpaceZ - shadowCameraNear >= 0.0 ) {
			float dp = ( shadowCameraFar * ( viewSpaceZ - shadowCameraNear ) ) / ( viewSpaceZ * ( shadowCameraFar - shadowCameraNear ) );
			dp += shadowBias;
			vec3 bd3D = normalize( lightToPosition );
			float depth = textureCube( shadowMap, bd3D ).r;
			#ifdef USE_REVERSED_DEPTH_BUFFER
				depth = 1.0 - depth;
			#endif
			shadow = step( dp, depth );
		}
		return mix( 1.0, shadow, shadowIntensity );
	}
	#endif
	#endif
#endif`,Uw=`#if NUM_SPOT_LIGHT_COORDS > 0
	uniform mat4 spotLightMatrix[ NUM_SPOT_LIGHT_COORDS ];
	varying vec4 vSpotLightCoord[ NUM_SPOT_LIGHT_COORDS ];
#endif
#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
		varying vec4 vSunShadowWorldPosition;
		varying vec3 vSunShadowWorldNormal;
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		uniform mat4 directionalShadowMatrix[ NUM_DIR_LIGHT_SHADOWS ];
		varying vec4 vDirectionalShadowCoord[ NUM_DIR_LIGHT_SHADOWS ];
		struct DirectionalLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform DirectionalLightShadow directionalLightShadows[ NUM_DIR_LIGHT_SHADOWS ];
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
		struct SpotLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
		};
		uniform SpotLightShadow spotLightShadows[ NUM_SPOT_LIGHT_SHADOWS ];
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		uniform mat4 pointShadowMatrix[ NUM_POINT_LIGHT_SHADOWS ];
		varying vec4 vPointShadowCoord[ NUM_POINT_LIGHT_SHADOWS ];
		struct PointLightShadow {
			float shadowIntensity;
			float shadowBias;
			float shadowNormalBias;
			float shadowRadius;
			vec2 shadowMapSize;
			float shadowCameraNear;
			float shadowCameraFar;
		};
		uniform PointLightShadow pointLightShadows[ NUM_POINT_LIGHT_SHADOWS ];
	#endif
#endif`,Ow=`#if ( defined( USE_SHADOWMAP ) && ( NUM_DIR_LIGHT_SHADOWS > 0 || NUM_SUN_LIGHT_SHADOWS > 0 || NUM_POINT_LIGHT_SHADOWS > 0 ) ) || ( NUM_SPOT_LIGHT_COORDS > 0 )
	#ifdef HAS_NORMAL
		vec3 shadowWorldNormal = transformNormalByInverseViewMatrix( transformedNormal, viewMatrix );
	#else
		vec3 shadowWorldNormal = vec3( 0.0 );
	#endif
	vec4 shadowWorldPosition;
#endif
#if defined( USE_SHADOWMAP )
	#if NUM_SUN_LIGHT_SHADOWS > 0
		vSunShadowWorldPosition = vec4( worldPosition.xyz, - mvPosition.z );
		vSunShadowWorldNormal = shadowWorldNormal;
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_DIR_LIGHT_SHADOWS; i ++ ) {
			shadowWorldPosition = worldPosition + vec4( shadowWorldNormal * directionalLightShadows[ i ].shadowNormalBias, 0 );
			vDirectionalShadowCoord[ i ] = directionalShadowMatrix[ i ] * shadowWorldPosition;
		}
		#pragma unroll_loop_end
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0
		#pragma unroll_loop_start
		for ( int i = 0; i < NUM_POINT_LIGHT_SHADOWS; i ++ ) {
			shadowWorldPosition = worldPosition + vec4( shadowWorldNormal * pointLightShadows[ i ].shadowNormalBias, 0 );
			vPointShadowCoord[ i ] = pointShadowMatrix[ i ] * shadowWorldPosition;
		}
		#pragma unroll_loop_end
	#endif
#endif
#if NUM_SPOT_LIGHT_COORDS > 0
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHT_COORDS; i ++ ) {
		shadowWorldPosition = worldPosition;
		#if ( defined( USE_SHADOWMAP ) && UNROLLED_LOOP_INDEX < NUM_SPOT_LIGHT_SHADOWS )
			shadowWorldPosition.xyz += shadowWorldNormal * spotLightShadows[ i ].shadowNormalBias;
		#endif
		vSpotLightCoord[ i ] = spotLightMatrix[ i ] * shadowWorldPosition;
	}
	#pragma unroll_loop_end
#endif`,Fw=`float getShadowMask() {
	float shadow = 1.0;
	#ifdef USE_SHADOWMAP
	#if NUM_SUN_LIGHT_SHADOWS > 0
	SunLightShadow sunLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SUN_LIGHT_SHADOWS; i ++ ) {
		sunLight = sunLightShadows[ i ];
		shadow *= receiveShadow ? getSunShadow( sunShadowMap[ i ], sunLight, UNROLLED_LOOP_INDEX ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_DIR_LIGHT_SHADOWS > 0
	DirectionalLightShadow directionalLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_DIR_LIGHT_SHADOWS; i ++ ) {
		directionalLight = directionalLightShadows[ i ];
		shadow *= receiveShadow ? getShadow( directionalShadowMap[ i ], directionalLight.shadowMapSize, directionalLight.shadowIntensity, directionalLight.shadowBias, directionalLight.shadowRadius, vDirectionalShadowCoord[ i ] ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_SPOT_LIGHT_SHADOWS > 0
	SpotLightShadow spotLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_SPOT_LIGHT_SHADOWS; i ++ ) {
		spotLight = spotLightShadows[ i ];
		shadow *= receiveShadow ? getShadow( spotShadowMap[ i ], spotLight.shadowMapSize, spotLight.shadowIntensity, spotLight.shadowBias, spotLight.shadowRadius, vSpotLightCoord[ i ] ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#if NUM_POINT_LIGHT_SHADOWS > 0 && ( defined( SHADOWMAP_TYPE_PCF ) || defined( SHADOWMAP_TYPE_BASIC ) )
	PointLightShadow pointLight;
	#pragma unroll_loop_start
	for ( int i = 0; i < NUM_POINT_LIGHT_SHADOWS; i ++ ) {
		pointLight = pointLightShadows[ i ];
		shadow *= receiveShadow ? getPointShadow( pointShadowMap[ i ], pointLight.shadowMapSize, pointLight.shadowIntensity, pointLight.shadowBias, pointLight.shadowRadius, vPointShadowCoord[ i ], pointLight.shadowCameraNear, pointLight.shadowCameraFar ) : 1.0;
	}
	#pragma unroll_loop_end
	#endif
	#endif
	return shadow;
}`,kw=`#ifdef USE_SKINNING
	mat4 boneMatX = getBoneMatrix( skinIndex.x );
	mat4 boneMatY = getBoneMatrix( skinIndex.y );
	mat4 boneMatZ = getBoneMatrix( skinIndex.z );
	mat4 boneMatW = getBoneMatrix( skinIndex.w );
#endif`,Bw=`#ifdef USE_SKINNING
	uniform mat4 bindMatrix;
	uniform mat4 bindMatrixInverse;
	uniform highp sampler2D boneTexture;
	mat4 getBoneMatrix( const in float i ) {
		int size = textureSize( boneTexture, 0 ).x;
		int j = int( i ) * 4;
		int x = j % size;
		int y = j / size;
		vec4 v1 = texelFetch( boneTexture, ivec2( x, y ), 0 );
		vec4 v2 = texelFetch( boneTexture, ivec2( x + 1, y ), 0 );
		vec4 v3 = texelFetch( boneTexture, ivec2( x + 2, y ), 0 );
		vec4 v4 = texelFetch( boneTexture, ivec2( x + 3, y ), 0 );
		return mat4( v1, v2, v3, v4 );
	}
#endif`,zw=`#ifdef USE_SKINNING
	vec4 skinVertex = bindMatrix * vec4( transformed, 1.0 );
	vec4 skinned = vec4( 0.0 );
	skinned += boneMatX * skinVertex * skinWeight.x;
	skinned += boneMatY * skinVertex * skinWeight.y;
	skinned += boneMatZ * skinVertex * skinWeight.z;
	skinned += boneMatW * skinVertex * skinWeight.w;
	transformed = ( bindMatrixInverse * skinned ).xyz;
#endif`,Hw=`#ifdef USE_SKINNING
	mat4 skinMatrix = mat4( 0.0 );
	skinMatrix += skinWeight.x * boneMatX;
	skinMatrix += skinWeight.y * boneMatY;
	skinMatrix += skinWeight.z * boneMatZ;
	skinMatrix += skinWeight.w * boneMatW;
	skinMatrix = bindMatrixInverse * skinMatrix * bindMatrix;
	objectNormal = vec4( skinMatrix * vec4( objectNormal, 0.0 ) ).xyz;
	#ifdef USE_TANGENT
		objectTangent = vec4( skinMatrix * vec4( objectTangent, 0.0 ) ).xyz;
	#endif
#endif`,Gw=`float specularStrength;
#ifdef USE_SPECULARMAP
	vec4 texelSpecular = texture2D( specularMap, vSpecularMapUv );
	specularStrength = texelSpecular.r;
#else
	specularStrength = 1.0;
#endif`,Vw=`#ifdef USE_SPECULARMAP
	uniform sampler2D specularMap;
#endif`,Ww=`#if defined( TONE_MAPPING )
	gl_FragColor.rgb = toneMapping( gl_FragColor.rgb );
#endif`,Xw=`#ifndef saturate
#define saturate( a ) clamp( a, 0.0, 1.0 )
#endif
uniform float toneMappingExposure;
vec3 LinearToneMapping( vec3 color ) {
	return saturate( toneMappingExposure * color );
}
vec3 ReinhardToneMapping( vec3 color ) {
	color *= toneMappingExposure;
	return saturate( color / ( vec3( 1.0 ) + color ) );
}
vec3 CineonToneMapping( vec3 color ) {
	color *= toneMappingExposure;
	color = max( vec3( 0.0 ), color - 0.004 );
	return pow( ( color * ( 6.2 * color + 0.5 ) ) / ( color * ( 6.2 * color + 1.7 ) + 0.06 ), vec3( 2.2 ) );
}
vec3 RRTAndODTFit( vec3 v ) {
	vec3 a = v * ( v + 0.0245786 ) - 0.000090537;
	vec3 b = v * ( 0.983729 * v + 0.4329510 ) + 0.238081;
	return a / b;
}
vec3 ACESFilmicToneMapping( vec3 color ) {
	const mat3 ACESInputMat = mat3(
		vec3( 0.59719, 0.07600, 0.02840 ),		vec3( 0.35458, 0.90834, 0.13383 ),
		vec3( 0.04823, 0.01566, 0.83777 )
	);
	const mat3 ACESOutputMat = mat3(
		vec3(  1.60475, -0.10208, -0.00327 ),		vec3( -0.53108,  1.10813, -0.07276 ),
		vec3( -0.07367, -0.00605,  1.07602 )
	);
	color *= toneMappingExposure / 0.6;
	color = ACESInputMat * color;
	color = RRTAndODTFit( color );
	color = ACESOutputMat * color;
	return saturate( color );
}
const mat3 LINEAR_REC2020_TO_LINEAR_SRGB = mat3(
	vec3( 1.6605, - 0.1246, - 0.0182 ),
	vec3( - 0.5876, 1.1329, - 0.1006 ),
	vec3( - 0.0728, - 0.0083, 1.1187 )
);
const mat3 LINEAR_SRGB_TO_LINEAR_REC2020 = mat3(
	vec3( 0.6274, 0.0691, 0.0164 ),
	vec3( 0.3293, 0.9195, 0.0880 ),
	vec3( 0.0433, 0.0113, 0.8956 )
);
vec3 agxDefaultContrastApprox( vec3 x ) {
	vec3 x2 = x * x;
	vec3 x4 = x2 * x2;
	return + 15.5 * x4 * x2
		- 40.14 * x4 * x
		+ 31.96 * x4
		- 6.868 * x2 * x
		+ 0.4298 * x2
		+ 0.1191 * x
		- 0.00232;
}
vec3 AgXToneMapping( vec3 color ) {
	const mat3 AgXInsetMatrix = mat3(
		vec3( 0.856627153315983, 0.137318972929847, 0.11189821299995 ),
		vec3( 0.0951212405381588, 0.761241990602591, 0.0767994186031903 ),
		vec3( 0.0482516061458583, 0.101439036467562, 0.811302368396859 )
	);
	const mat3 AgXOutsetMatrix = mat3(
		vec3( 1.1271005818144368, - 0.1413297634984383, - 0.14132976349843826 ),
		vec3( - 0.11060664309660323, 1.157823702216272, - 0.11060664309660294 ),
		vec3( - 0.016493938717834573, - 0.016493938717834257, 1.2519364065950405 )
	);
	const float AgxMinEv = - 12.47393;	const float AgxMaxEv = 4.026069;
	color *= toneMappingExposure;
	color = LINEAR_SRGB_TO_LINEAR_REC2020 * color;
	color = AgXInsetMatrix * color;
	color = max( color, 1e-10 );	color = log2( color );
	color = ( color - AgxMinEv ) / ( AgxMaxEv - AgxMinEv );
	color = clamp( color, 0.0, 1.0 );
	color = agxDefaultContrastApprox( color );
	color = AgXOutsetMatrix * color;
	color = pow( max( vec3( 0.0 ), color ), vec3( 2.2 ) );
	color = LINEAR_REC2020_TO_LINEAR_SRGB * color;
	color = clamp( color, 0.0, 1.0 );
	return color;
}
vec3 NeutralToneMapping( vec3 color ) {
	const float StartCompression = 0.8 - 0.04;
	const float Desaturation = 0.15;
	color *= toneMappingExposure;
	float x = min( color.r, min( color.g, color.b ) );
	float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
	color -= offset;
	float peak = max( color.r, max( color.g, color.b ) );
	if ( peak < StartCompression ) return color;
	float d = 1. - StartCompression;
	float newPeak = 1. - d * d / ( peak + d - StartCompression );
	color *= newPeak / peak;
	float g = 1. - 1. / ( Desaturation * ( peak - newPeak ) + 1. );
	return mix( color, vec3( newPeak ), g );
}
vec3 CustomToneMapping( vec3 color ) { return color; }`,Yw=`#ifdef USE_TRANSMISSION
	material.transmission = transmission;
	material.transmissionAlpha = 1.0;
	material.thickness = thickness;
	material.attenuationDistance = attenuationDistance;
	material.attenuationColor = attenuationColor;
	#ifdef USE_TRANSMISSIONMAP
		material.transmission *= texture2D( transmissionMap, vTransmissionMapUv ).r;
	#endif
	#ifdef USE_THICKNESSMAP
		material.thickness *= texture2D( thicknessMap, vThicknessMapUv ).g;
	#endif
	vec3 pos = vWorldPosition;
	vec3 v = normalize( cameraPosition - pos );
	vec3 n = transformNormalByInverseViewMatrix( normal, viewMatrix );
	vec4 transmitted = getIBLVolumeRefraction(
		n, v, material.roughness, material.diffuseContribution, material.specularColorBlended, material.specularF90,
		pos, modelMatrix, viewMatrix, projectionMatrix, material.dispersion, material.ior, material.thickness,
		material.attenuationColor, material.attenuationDistance );
	material.transmissionAlpha = mix( material.transmissionAlpha, transmitted.a, material.transmission );
	totalDiffuse = mix( totalDiffuse, transmitted.rgb, material.transmission );
#endif`,qw=`#ifdef USE_TRANSMISSION
	uniform float transmission;
	uniform float thickness;
	uniform float attenuationDistance;
	uniform vec3 attenuationColor;
	#ifdef USE_TRANSMISSIONMAP
		uniform sampler2D transmissionMap;
	#endif
	#ifdef USE_THICKNESSMAP
		uniform sampler2D thicknessMap;
	#endif
	uniform vec2 transmissionSamplerSize;
	uniform sampler2D transmissionSamplerMap;
	uniform mat4 modelMatrix;
	uniform mat4 projectionMatrix;
	varying vec3 vWorldPosition;
	float w0( float a ) {
		return ( 1.0 / 6.0 ) * ( a * ( a * ( - a + 3.0 ) - 3.0 ) + 1.0 );
	}
	float w1( float a ) {
		return ( 1.0 / 6.0 ) * ( a *  a * ( 3.0 * a - 6.0 ) + 4.0 );
	}
	float w2( float a ){
		return ( 1.0 / 6.0 ) * ( a * ( a * ( - 3.0 * a + 3.0 ) + 3.0 ) + 1.0 );
	}
	float w3( float a ) {
		return ( 1.0 / 6.0 ) * ( a * a * a );
	}
	float g0( float a ) {
		return w0( a ) + w1( a );
	}
	float g1( float a ) {
		return w2( a ) + w3( a );
	}
	float h0( float a ) {
		return - 1.0 + w1( a ) / ( w0( a ) + w1( a ) );
	}
	float h1( float a ) {
		return 1.0 + w3( a ) / ( w2( a ) + w3( a ) );
	}
	vec4 bicubic( sampler2D tex, vec2 uv, vec4 texelSize, float lod ) {
		uv = uv * texelSize.zw + 0.5;
		vec2 iuv = floor( uv );
		vec2 fuv = fract( uv );
		float g0x = g0( fuv.x );
		float g1x = g1( fuv.x );
		float h0x = h0( fuv.x );
		float h1x = h1( fuv.x );
		float h0y = h0( fuv.y );
		float h1y = h1( fuv.y );
		vec2 p0 = ( vec2( iuv.x + h0x, iuv.y + h0y ) - 0.5 ) * texelSize.xy;
		vec2 p1 = ( vec2( iuv.x + h1x, iuv.y + h0y ) - 0.5 ) * texelSize.xy;
		vec2 p2 = ( vec2( iuv.x + h0x, iuv.y + h1y ) - 0.5 ) * texelSize.xy;
		vec2 p3 = ( vec2( iuv.x + h1x, iuv.y + h1y ) - 0.5 ) * texelSize.xy;
		return g0( fuv.y ) * ( g0x * textureLod( tex, p0, lod ) + g1x * textureLod( tex, p1, lod ) ) +
			g1( fuv.y ) * ( g0x * textureLod( tex, p2, lod ) + g1x * textureLod( tex, p3, lod ) );
	}
	vec4 textureBicubic( sampler2D sampler, vec2 uv, float lod ) {
		vec2 fLodSize = vec2( textureSize( sampler, int( lod ) ) );
		vec2 cLodSize = vec2( textureSize( sampler, int( lod + 1.0 ) ) );
		vec2 fLodSizeInv = 1.0 / fLodSize;
		vec2 cLodSizeInv = 1.0 / cLodSize;
		vec4 fSample = bicubic( sampler, uv, vec4( fLodSizeInv, fLodSize ), floor( lod ) );
		vec4 cSample = bicubic( sampler, uv, vec4( cLodSizeInv, cLodSize ), ceil( lod ) );
		return mix( fSample, cSample, fract( lod ) );
	}
	vec3 getVolumeTransmissionRay( const in vec3 n, const in vec3 v, const in float thickness, const in float ior, const in mat4 modelMatrix ) {
		vec3 refractionVector = refract( - v, normalize( n ), 1.0 / ior );
		vec3 modelScale;
		modelScale.x = length( vec3( modelMatrix[ 0 ].xyz ) );
		modelScale.y = length( vec3( modelMatrix[ 1 ].xyz ) );
		modelScale.z = length( vec3( modelMatrix[ 2 ].xyz ) );
		return normalize( refractionVector ) * thickness * modelScale;
	}
	float applyIorToRoughness( const in float roughness, const in float ior ) {
		return roughness * clamp( ior * 2.0 - 2.0, 0.0, 1.0 );
	}
	vec4 getTransmissionSample( const in vec2 fragCoord, const in float roughness, const in float ior ) {
		float lod = log2( transmissionSamplerSize.x ) * applyIorToRoughness( roughness, ior );
		return textureBicubic( transmissionSamplerMap, fragCoord.xy, lod );
	}
	vec3 volumeAttenuation( const in float transmissionDistance, const in vec3 attenuationColor, const in float attenuationDistance ) {
		if ( isinf( attenuationDistance ) ) {
			return vec3( 1.0 );
		} else {
			vec3 attenuationCoefficient = -log( attenuationColor ) / attenuationDistance;
			vec3 transmittance = exp( - attenuationCoefficient * transmissionDistance );			return transmittance;
		}
	}
	vec4 getIBLVolumeRefraction( const in vec3 n, const in vec3 v, const in float roughness, const in vec3 diffuseColor,
		const in vec3 specularColor, const in float specularF90, const in vec3 position, const in mat4 modelMatrix,
		const in mat4 viewMatrix, const in mat4 projMatrix, const in float dispersion, const in float ior, const in float thickness,
		const in vec3 attenuationColor, const in float attenuationDistance ) {
		vec4 transmittedLight;
		vec3 transmittance;
		#ifdef USE_DISPERSION
			float halfSpread = ( ior - 1.0 ) * 0.025 * dispersion;
			vec3 iors = vec3( ior - halfSpread, ior, ior + halfSpread );
			for ( int i = 0; i < 3; i ++ ) {
				vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, iors[ i ], modelMatrix );
				vec3 refractedRayExit = position + transmissionRay;
				vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
				vec2 refractionCoords = ndcPos.xy / ndcPos.w;
				refractionCoords += 1.0;
				refractionCoords /= 2.0;
				vec4 transmissionSample = getTransmissionSample( refractionCoords, roughness, iors[ i ] );
				transmittedLight[ i ] = transmissionSample[ i ];
				transmittedLight.a += transmissionSample.a;
				transmittance[ i ] = diffuseColor[ i ] * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance )[ i ];
			}
			transmittedLight.a /= 3.0;
		#else
			vec3 transmissionRay = getVolumeTransmissionRay( n, v, thickness, ior, modelMatrix );
			vec3 refractedRayExit = position + transmissionRay;
			vec4 ndcPos = projMatrix * viewMatrix * vec4( refractedRayExit, 1.0 );
			vec2 refractionCoords = ndcPos.xy / ndcPos.w;
			refractionCoords += 1.0;
			refractionCoords /= 2.0;
			transmittedLight = getTransmissionSample( refractionCoords, roughness, ior );
			transmittance = diffuseColor * volumeAttenuation( length( transmissionRay ), attenuationColor, attenuationDistance );
		#endif
		vec3 attenuatedColor = transmittance * transmittedLight.rgb;
		vec3 F = EnvironmentBRDF( n, v, specularColor, specularF90, roughness );
		float transmittanceFactor = ( transmittance.r + transmittance.g + transmittance.b ) / 3.0;
		return vec4( ( 1.0 - F ) * attenuatedColor, 1.0 - ( 1.0 - transmittedLight.a ) * transmittanceFactor );
	}
#endif`,$w=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	varying vec2 vUv;
#endif
#ifdef USE_MAP
	varying vec2 vMapUv;
#endif
#ifdef USE_ALPHAMAP
	varying vec2 vAlphaMapUv;
#endif
#ifdef USE_LIGHTMAP
	varying vec2 vLightMapUv;
#endif
#ifdef USE_AOMAP
	varying vec2 vAoMapUv;
#endif
#ifdef USE_BUMPMAP
	varying vec2 vBumpMapUv;
#endif
#ifdef USE_NORMALMAP
	varying vec2 vNormalMapUv;
#endif
#ifdef USE_EMISSIVEMAP
	varying vec2 vEmissiveMapUv;
#endif
#ifdef USE_METALNESSMAP
	varying vec2 vMetalnessMapUv;
#endif
#ifdef USE_ROUGHNESSMAP
	varying vec2 vRoughnessMapUv;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	varying vec2 vDiffuseRoughnessMapUv;
#endif
#ifdef USE_ANISOTROPYMAP
	varying vec2 vAnisotropyMapUv;
#endif
#ifdef USE_CLEARCOATMAP
	varying vec2 vClearcoatMapUv;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	varying vec2 vClearcoatNormalMapUv;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	varying vec2 vClearcoatRoughnessMapUv;
#endif
#ifdef USE_IRIDESCENCEMAP
	varying vec2 vIridescenceMapUv;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	varying vec2 vIridescenceThicknessMapUv;
#endif
#ifdef USE_SHEEN_COLORMAP
	varying vec2 vSheenColorMapUv;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	varying vec2 vSheenRoughnessMapUv;
#endif
#ifdef USE_SPECULARMAP
	varying vec2 vSpecularMapUv;
#endif
#ifdef USE_SPECULAR_COLORMAP
	varying vec2 vSpecularColorMapUv;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	varying vec2 vSpecularIntensityMapUv;
#endif
#ifdef USE_TRANSMISSIONMAP
	uniform mat3 transmissionMapTransform;
	varying vec2 vTransmissionMapUv;
#endif
#ifdef USE_THICKNESSMAP
	uniform mat3 thicknessMapTransform;
	varying vec2 vThicknessMapUv;
#endif`,Zw=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	varying vec2 vUv;
#endif
#ifdef USE_MAP
	uniform mat3 mapTransform;
	varying vec2 vMapUv;
#endif
#ifdef USE_ALPHAMAP
	uniform mat3 alphaMapTransform;
	varying vec2 vAlphaMapUv;
#endif
#ifdef USE_LIGHTMAP
	uniform mat3 lightMapTransform;
	varying vec2 vLightMapUv;
#endif
#ifdef USE_AOMAP
	uniform mat3 aoMapTransform;
	varying vec2 vAoMapUv;
#endif
#ifdef USE_BUMPMAP
	uniform mat3 bumpMapTransform;
	varying vec2 vBumpMapUv;
#endif
#ifdef USE_NORMALMAP
	uniform mat3 normalMapTransform;
	varying vec2 vNormalMapUv;
#endif
#ifdef USE_DISPLACEMENTMAP
	uniform mat3 displacementMapTransform;
	varying vec2 vDisplacementMapUv;
#endif
#ifdef USE_EMISSIVEMAP
	uniform mat3 emissiveMapTransform;
	varying vec2 vEmissiveMapUv;
#endif
#ifdef USE_METALNESSMAP
	uniform mat3 metalnessMapTransform;
	varying vec2 vMetalnessMapUv;
#endif
#ifdef USE_ROUGHNESSMAP
	uniform mat3 roughnessMapTransform;
	varying vec2 vRoughnessMapUv;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	uniform mat3 diffuseRoughnessMapTransform;
	varying vec2 vDiffuseRoughnessMapUv;
#endif
#ifdef USE_ANISOTROPYMAP
	uniform mat3 anisotropyMapTransform;
	varying vec2 vAnisotropyMapUv;
#endif
#ifdef USE_CLEARCOATMAP
	uniform mat3 clearcoatMapTransform;
	varying vec2 vClearcoatMapUv;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	uniform mat3 clearcoatNormalMapTransform;
	varying vec2 vClearcoatNormalMapUv;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	uniform mat3 clearcoatRoughnessMapTransform;
	varying vec2 vClearcoatRoughnessMapUv;
#endif
#ifdef USE_SHEEN_COLORMAP
	uniform mat3 sheenColorMapTransform;
	varying vec2 vSheenColorMapUv;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	uniform mat3 sheenRoughnessMapTransform;
	varying vec2 vSheenRoughnessMapUv;
#endif
#ifdef USE_IRIDESCENCEMAP
	uniform mat3 iridescenceMapTransform;
	varying vec2 vIridescenceMapUv;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	uniform mat3 iridescenceThicknessMapTransform;
	varying vec2 vIridescenceThicknessMapUv;
#endif
#ifdef USE_SPECULARMAP
	uniform mat3 specularMapTransform;
	varying vec2 vSpecularMapUv;
#endif
#ifdef USE_SPECULAR_COLORMAP
	uniform mat3 specularColorMapTransform;
	varying vec2 vSpecularColorMapUv;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	uniform mat3 specularIntensityMapTransform;
	varying vec2 vSpecularIntensityMapUv;
#endif
#ifdef USE_TRANSMISSIONMAP
	uniform mat3 transmissionMapTransform;
	varying vec2 vTransmissionMapUv;
#endif
#ifdef USE_THICKNESSMAP
	uniform mat3 thicknessMapTransform;
	varying vec2 vThicknessMapUv;
#endif`,Kw=`#if defined( USE_UV ) || defined( USE_ANISOTROPY )
	vUv = vec3( uv, 1 ).xy;
#endif
#ifdef USE_MAP
	vMapUv = ( mapTransform * vec3( MAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ALPHAMAP
	vAlphaMapUv = ( alphaMapTransform * vec3( ALPHAMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_LIGHTMAP
	vLightMapUv = ( lightMapTransform * vec3( LIGHTMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_AOMAP
	vAoMapUv = ( aoMapTransform * vec3( AOMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_BUMPMAP
	vBumpMapUv = ( bumpMapTransform * vec3( BUMPMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_NORMALMAP
	vNormalMapUv = ( normalMapTransform * vec3( NORMALMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_DISPLACEMENTMAP
	vDisplacementMapUv = ( displacementMapTransform * vec3( DISPLACEMENTMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_EMISSIVEMAP
	vEmissiveMapUv = ( emissiveMapTransform * vec3( EMISSIVEMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_METALNESSMAP
	vMetalnessMapUv = ( metalnessMapTransform * vec3( METALNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ROUGHNESSMAP
	vRoughnessMapUv = ( roughnessMapTransform * vec3( ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_DIFFUSE_ROUGHNESSMAP
	vDiffuseRoughnessMapUv = ( diffuseRoughnessMapTransform * vec3( DIFFUSE_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_ANISOTROPYMAP
	vAnisotropyMapUv = ( anisotropyMapTransform * vec3( ANISOTROPYMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOATMAP
	vClearcoatMapUv = ( clearcoatMapTransform * vec3( CLEARCOATMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOAT_NORMALMAP
	vClearcoatNormalMapUv = ( clearcoatNormalMapTransform * vec3( CLEARCOAT_NORMALMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_CLEARCOAT_ROUGHNESSMAP
	vClearcoatRoughnessMapUv = ( clearcoatRoughnessMapTransform * vec3( CLEARCOAT_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_IRIDESCENCEMAP
	vIridescenceMapUv = ( iridescenceMapTransform * vec3( IRIDESCENCEMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_IRIDESCENCE_THICKNESSMAP
	vIridescenceThicknessMapUv = ( iridescenceThicknessMapTransform * vec3( IRIDESCENCE_THICKNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SHEEN_COLORMAP
	vSheenColorMapUv = ( sheenColorMapTransform * vec3( SHEEN_COLORMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SHEEN_ROUGHNESSMAP
	vSheenRoughnessMapUv = ( sheenRoughnessMapTransform * vec3( SHEEN_ROUGHNESSMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULARMAP
	vSpecularMapUv = ( specularMapTransform * vec3( SPECULARMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULAR_COLORMAP
	vSpecularColorMapUv = ( specularColorMapTransform * vec3( SPECULAR_COLORMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_SPECULAR_INTENSITYMAP
	vSpecularIntensityMapUv = ( specularIntensityMapTransform * vec3( SPECULAR_INTENSITYMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_TRANSMISSIONMAP
	vTransmissionMapUv = ( transmissionMapTransform * vec3( TRANSMISSIONMAP_UV, 1 ) ).xy;
#endif
#ifdef USE_THICKNESSMAP
	vThicknessMapUv = ( thicknessMapTransform * vec3( THICKNESSMAP_UV, 1 ) ).xy;
#endif`,Jw=`#if defined( USE_ENVMAP ) || defined( DISTANCE ) || defined ( USE_SHADOWMAP ) || defined ( USE_TRANSMISSION ) || NUM_SPOT_LIGHT_COORDS > 0
	vec4 worldPosition = vec4( transformed, 1.0 );
	#ifdef USE_BATCHING
		worldPosition = batchingMatrix * worldPosition;
	#endif
	#ifdef USE_INSTANCING
		worldPosition = instanceMatrix * worldPosition;
	#endif
	worldPosition = modelMatrix * worldPosition;
#endif`;const jw=`varying vec2 vUv;
uniform mat3 uvTransform;
void main() {
	vUv = ( uvTransform * vec3( uv, 1 ) ).xy;
	gl_Position = vec4( position.xy, 1.0, 1.0 );
}`,Qw=`uniform sampler2D t2D;
uniform float backgroundIntensity;
varying vec2 vUv;
void main() {
	vec4 texColor = texture2D( t2D, vUv );
	#ifdef DECODE_VIDEO_TEXTURE
		texColor = vec4( mix( pow( texColor.rgb * 0.9478672986 + vec3( 0.0521327014 ), vec3( 2.4 ) ), texColor.rgb * 0.0773993808, vec3( lessThanEqual( texColor.rgb, vec3( 0.04045 ) ) ) ), texColor.w );
	#endif
	texColor.rgb *= backgroundIntensity;
	gl_FragColor = texColor;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,e1=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
	gl_Position.z = gl_Position.w;
}`,t1=`uniform float backgroundBlurriness;
uniform float backgroundIntensity;
uniform mat3 backgroundRotation;
varying vec3 vWorldDirection;
#include <envmap_common_pars_fragment>
void main() {
	#ifdef ENVMAP_TYPE_PMREM
		vec4 texColor = textureLod( envMap, backgroundRotation * vWorldDirection, roughnessToMip( backgroundBlurriness ) );
	#else
		vec4 texColor = textureCube( envMap, backgroundRotation * vWorldDirection );
	#endif
	texColor.rgb *= backgroundIntensity;
	gl_FragColor = texColor;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,n1=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
	gl_Position.z = gl_Position.w;
}`,i1=`uniform samplerCube tCube;
uniform float tFlip;
uniform float opacity;
varying vec3 vWorldDirection;
void main() {
	vec4 texColor = textureCube( tCube, vec3( tFlip * vWorldDirection.x, vWorldDirection.yz ) );
	gl_FragColor = texColor;
	gl_FragColor.a *= opacity;
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,r1=`#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
varying vec2 vHighPrecisionZW;
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <skinbase_vertex>
	#include <morphinstance_vertex>
	#ifdef USE_DISPLACEMENTMAP
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vHighPrecisionZW = gl_Position.zw;
}`,s1=`#if DEPTH_PACKING == 3200
	uniform float opacity;
#endif
#include <common>
#include <packing>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
varying vec2 vHighPrecisionZW;
void main() {
	vec4 diffuseColor = vec4( 1.0 );
	#include <clipping_planes_fragment>
	#if DEPTH_PACKING == 3200
		diffuseColor.a = opacity;
	#endif
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <logdepthbuf_fragment>
	#ifdef USE_REVERSED_DEPTH_BUFFER
		float fragCoordZ = vHighPrecisionZW[ 0 ] / vHighPrecisionZW[ 1 ];
	#else
		float fragCoordZ = 0.5 * vHighPrecisionZW[ 0 ] / vHighPrecisionZW[ 1 ] + 0.5;
	#endif
	#if DEPTH_PACKING == 3200
		gl_FragColor = vec4( vec3( 1.0 - fragCoordZ ), opacity );
	#elif DEPTH_PACKING == 3201
		gl_FragColor = packDepthToRGBA( fragCoordZ );
	#elif DEPTH_PACKING == 3202
		gl_FragColor = vec4( packDepthToRGB( fragCoordZ ), 1.0 );
	#elif DEPTH_PACKING == 3203
		gl_FragColor = vec4( packDepthToRG( fragCoordZ ), 0.0, 1.0 );
	#endif
}`,o1=`#define DISTANCE
varying vec3 vWorldPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <skinbase_vertex>
	#include <morphinstance_vertex>
	#ifdef USE_DISPLACEMENTMAP
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <worldpos_vertex>
	#include <clipping_planes_vertex>
	vWorldPosition = worldPosition.xyz;
}`,a1=`#define DISTANCE
uniform vec3 referencePosition;
uniform float nearDistance;
uniform float farDistance;
varying vec3 vWorldPosition;
#include <common>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( 1.0 );
	#include <clipping_planes_fragment>
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	float dist = length( vWorldPosition - referencePosition );
	dist = ( dist - nearDistance ) / ( farDistance - nearDistance );
	dist = saturate( dist );
	gl_FragColor = vec4( dist, 0.0, 0.0, 1.0 );
}`,l1=`varying vec3 vWorldDirection;
#include <common>
void main() {
	vWorldDirection = transformDirection( position, modelMatrix );
	#include <begin_vertex>
	#include <project_vertex>
}`,c1=`uniform sampler2D tEquirect;
varying vec3 vWorldDirection;
#include <common>
void main() {
	vec3 direction = normalize( vWorldDirection );
	vec2 sampleUV = equirectUv( direction );
	gl_FragColor = texture2D( tEquirect, sampleUV );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
}`,u1=`uniform float scale;
attribute float lineDistance;
varying float vLineDistance;
#include <common>
#include <uv_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	vLineDistance = scale * lineDistance;
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
}`,h1=`uniform vec3 diffuse;
uniform float opacity;
uniform float dashSize;
uniform float totalSize;
varying float vLineDistance;
#include <common>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	if ( mod( vLineDistance, totalSize ) > dashSize ) {
		discard;
	}
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,f1=`#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#if defined ( USE_ENVMAP ) || defined ( USE_SKINNING )
		#include <beginnormal_vertex>
		#include <morphnormal_vertex>
		#include <skinbase_vertex>
		#include <skinnormal_vertex>
		#include <defaultnormal_vertex>
	#endif
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <fog_vertex>
}`,d1=`uniform vec3 diffuse;
uniform float opacity;
#ifndef FLAT_SHADED
	varying vec3 vNormal;
#endif
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <fog_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	#ifdef USE_LIGHTMAP
		vec4 lightMapTexel = texture2D( lightMap, vLightMapUv );
		reflectedLight.indirectDiffuse += lightMapTexel.rgb * lightMapIntensity * RECIPROCAL_PI;
	#else
		reflectedLight.indirectDiffuse += vec3( 1.0 );
	#endif
	#include <aomap_fragment>
	reflectedLight.indirectDiffuse *= diffuseColor.rgb;
	vec3 outgoingLight = reflectedLight.indirectDiffuse;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,p1=`#define LAMBERT
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,m1=`#define LAMBERT
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_lambert_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_lambert_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + totalEmissiveRadiance;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,g1=`#define MATCAP
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <color_pars_vertex>
#include <displacementmap_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
	vViewPosition = - mvPosition.xyz;
}`,_1=`#define MATCAP
uniform vec3 diffuse;
uniform float opacity;
uniform sampler2D matcap;
varying vec3 vViewPosition;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <normal_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	vec3 viewDir = normalize( vViewPosition );
	vec3 x = normalize( vec3( viewDir.z, 0.0, - viewDir.x ) );
	vec3 y = cross( viewDir, x );
	vec2 uv = vec2( dot( x, normal ), dot( y, normal ) ) * 0.495 + 0.5;
	#ifdef USE_MATCAP
		vec4 matcapColor = texture2D( matcap, uv );
	#else
		vec4 matcapColor = vec4( vec3( mix( 0.2, 0.8, uv.y ) ), 1.0 );
	#endif
	vec3 outgoingLight = diffuseColor.rgb * matcapColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,v1=`#define NORMAL
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	varying vec3 vViewPosition;
#endif
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	vViewPosition = - mvPosition.xyz;
#endif
}`,x1=`#define NORMAL
uniform float opacity;
#if defined( FLAT_SHADED ) || defined( USE_BUMPMAP ) || defined( USE_NORMALMAP_TANGENTSPACE )
	varying vec3 vViewPosition;
#endif
#include <uv_pars_fragment>
#include <normal_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( 0.0, 0.0, 0.0, opacity );
	#include <clipping_planes_fragment>
	#include <logdepthbuf_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	gl_FragColor = vec4( normalize( normal ) * 0.5 + 0.5, diffuseColor.a );
	#ifdef OPAQUE
		gl_FragColor.a = 1.0;
	#endif
}`,y1=`#define PHONG
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <envmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <envmap_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,S1=`#define PHONG
uniform vec3 diffuse;
uniform vec3 emissive;
uniform vec3 specular;
uniform float shininess;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_phong_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <specularmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <specularmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_phong_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + reflectedLight.directSpecular + reflectedLight.indirectSpecular + totalEmissiveRadiance;
	#include <envmap_fragment>
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,M1=`#define STANDARD
varying vec3 vViewPosition;
#ifdef USE_TRANSMISSION
	varying vec3 vWorldPosition;
#endif
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
#ifdef USE_TRANSMISSION
	vWorldPosition = worldPosition.xyz;
#endif
}`,b1=`#define STANDARD
#ifdef PHYSICAL
	#define IOR
	#define USE_SPECULAR
#endif
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float roughness;
uniform float metalness;
uniform float opacity;
#ifdef IOR
	uniform float ior;
#endif
#ifdef USE_SPECULAR
	uniform float specularIntensity;
	uniform vec3 specularColor;
	#ifdef USE_SPECULAR_COLORMAP
		uniform sampler2D specularColorMap;
	#endif
	#ifdef USE_SPECULAR_INTENSITYMAP
		uniform sampler2D specularIntensityMap;
	#endif
#endif
#ifdef USE_CLEARCOAT
	uniform float clearcoat;
	uniform float clearcoatRoughness;
#endif
#ifdef USE_DIFFUSE_ROUGHNESS
	uniform float diffuseRoughness;
	#ifdef USE_DIFFUSE_ROUGHNESSMAP
		uniform sampler2D diffuseRoughnessMap;
	#endif
#endif
#ifdef USE_DISPERSION
	uniform float dispersion;
#endif
#ifdef USE_RETROREFLECTION
	uniform float retroreflectivity;
#endif
#ifdef USE_IRIDESCENCE
	uniform float iridescence;
	uniform float iridescenceIOR;
	uniform float iridescenceThicknessMinimum;
	uniform float iridescenceThicknessMaximum;
#endif
#ifdef USE_SHEEN
	uniform vec3 sheenColor;
	uniform float sheenRoughness;
	#ifdef USE_SHEEN_COLORMAP
		uniform sampler2D sheenColorMap;
	#endif
	#ifdef USE_SHEEN_ROUGHNESSMAP
		uniform sampler2D sheenRoughnessMap;
	#endif
#endif
#ifdef USE_ANISOTROPY
	uniform vec2 anisotropyVector;
	#ifdef USE_ANISOTROPYMAP
		uniform sampler2D anisotropyMap;
	#endif
#endif
varying vec3 vViewPosition;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <iridescence_fragment>
#include <envmap_common_pars_fragment>
#include <envmap_physical_pars_fragment>
#include <fog_pars_fragment>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_physical_pars_fragment>
#include <transmission_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <clearcoat_pars_fragment>
#include <iridescence_pars_fragment>
#include <roughnessmap_pars_fragment>
#include <metalnessmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <roughnessmap_fragment>
	#include <metalnessmap_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <clearcoat_normal_fragment_begin>
	#include <clearcoat_normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_physical_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 totalDiffuse = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse;
	vec3 totalSpecular = reflectedLight.directSpecular + reflectedLight.indirectSpecular;
	#include <transmission_fragment>
	vec3 outgoingLight = totalDiffuse + totalSpecular + totalEmissiveRadiance;
	#ifdef USE_SHEEN
 
		outgoingLight = outgoingLight + sheenSpecularDirect + sheenSpecularIndirect;
 
 	#endif
	#ifdef USE_CLEARCOAT
		float dotNVcc = saturate( dot( geometryClearcoatNormal, geometryViewDir ) );
		vec3 Fcc = F_Schlick( material.clearcoatF0, material.clearcoatF90, dotNVcc );
		outgoingLight = outgoingLight * ( 1.0 - material.clearcoat * Fcc ) + ( clearcoatSpecularDirect + clearcoatSpecularIndirect ) * material.clearcoat;
	#endif
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,E1=`#define TOON
varying vec3 vViewPosition;
#include <common>
#include <batching_pars_vertex>
#include <uv_pars_vertex>
#include <displacementmap_pars_vertex>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <normal_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <shadowmap_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <normal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <displacementmap_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	vViewPosition = - mvPosition.xyz;
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,w1=`#define TOON
uniform vec3 diffuse;
uniform vec3 emissive;
uniform float opacity;
#include <common>
#include <dithering_pars_fragment>
#include <color_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <aomap_pars_fragment>
#include <lightmap_pars_fragment>
#include <emissivemap_pars_fragment>
#include <gradientmap_pars_fragment>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <normal_pars_fragment>
#include <lights_toon_pars_fragment>
#include <shadowmap_pars_fragment>
#include <bumpmap_pars_fragment>
#include <normalmap_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	ReflectedLight reflectedLight = ReflectedLight( vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ), vec3( 0.0 ) );
	vec3 totalEmissiveRadiance = emissive;
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <color_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	#include <normal_fragment_begin>
	#include <normal_fragment_maps>
	#include <emissivemap_fragment>
	#include <lights_toon_fragment>
	#include <lights_fragment_begin>
	#include <lights_fragment_maps>
	#include <lights_fragment_end>
	#include <aomap_fragment>
	vec3 outgoingLight = reflectedLight.directDiffuse + reflectedLight.indirectDiffuse + totalEmissiveRadiance;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
	#include <dithering_fragment>
}`,A1=`uniform float size;
uniform float scale;
#include <common>
#include <color_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
#ifdef USE_POINTS_UV
	varying vec2 vUv;
	uniform mat3 uvTransform;
#endif
void main() {
	#ifdef USE_POINTS_UV
		vUv = ( uvTransform * vec3( uv, 1 ) ).xy;
	#endif
	#include <color_vertex>
	#include <morphinstance_vertex>
	#include <morphcolor_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <project_vertex>
	gl_PointSize = size;
	#ifdef USE_SIZEATTENUATION
		bool isPerspective = isPerspectiveMatrix( projectionMatrix );
		if ( isPerspective ) gl_PointSize *= ( scale / - mvPosition.z );
	#endif
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <worldpos_vertex>
	#include <fog_vertex>
}`,T1=`uniform vec3 diffuse;
uniform float opacity;
#include <common>
#include <color_pars_fragment>
#include <map_particle_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_particle_fragment>
	#include <color_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,R1=`#include <common>
#include <batching_pars_vertex>
#include <fog_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <shadowmap_pars_vertex>
void main() {
	#include <batching_vertex>
	#include <beginnormal_vertex>
	#include <morphinstance_vertex>
	#include <morphnormal_vertex>
	#include <skinbase_vertex>
	#include <skinnormal_vertex>
	#include <defaultnormal_vertex>
	#include <begin_vertex>
	#include <morphtarget_vertex>
	#include <skinning_vertex>
	#include <project_vertex>
	#include <logdepthbuf_vertex>
	#include <worldpos_vertex>
	#include <shadowmap_vertex>
	#include <fog_vertex>
}`,C1=`uniform vec3 color;
uniform float opacity;
#include <common>
#include <fog_pars_fragment>
#include <bsdfs>
#include <lights_pars_begin>
#include <logdepthbuf_pars_fragment>
#include <shadowmap_pars_fragment>
#include <shadowmask_pars_fragment>
void main() {
	#include <logdepthbuf_fragment>
	gl_FragColor = vec4( color, opacity * ( 1.0 - getShadowMask() ) );
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
	#include <premultiplied_alpha_fragment>
}`,P1=`uniform float rotation;
uniform vec2 center;
#include <common>
#include <uv_pars_vertex>
#include <fog_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>
void main() {
	#include <uv_vertex>
	vec4 mvPosition = modelViewMatrix[ 3 ];
	vec2 scale = vec2( length( modelMatrix[ 0 ].xyz ), length( modelMatrix[ 1 ].xyz ) );
	#ifndef USE_SIZEATTENUATION
		bool isPerspective = isPerspectiveMatrix( projectionMatrix );
		if ( isPerspective ) scale *= - mvPosition.z;
	#endif
	vec2 alignedPosition = ( position.xy - ( center - vec2( 0.5 ) ) ) * scale;
	vec2 rotatedPosition;
	rotatedPosition.x = cos( rotation ) * alignedPosition.x - sin( rotation ) * alignedPosition.y;
	rotatedPosition.y = sin( rotation ) * alignedPosition.x + cos( rotation ) * alignedPosition.y;
	mvPosition.xy += rotatedPosition;
	gl_Position = projectionMatrix * mvPosition;
	#include <logdepthbuf_vertex>
	#include <clipping_planes_vertex>
	#include <fog_vertex>
}`,L1=`uniform vec3 diffuse;
uniform float opacity;
#include <common>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>
#include <alphahash_pars_fragment>
#include <fog_pars_fragment>
#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
void main() {
	vec4 diffuseColor = vec4( diffuse, opacity );
	#include <clipping_planes_fragment>
	vec3 outgoingLight = vec3( 0.0 );
	#include <logdepthbuf_fragment>
	#include <map_fragment>
	#include <alphamap_fragment>
	#include <alphatest_fragment>
	#include <alphahash_fragment>
	outgoingLight = diffuseColor.rgb;
	#include <opaque_fragment>
	#include <tonemapping_fragment>
	#include <colorspace_fragment>
	#include <fog_fragment>
}`,ut={alphahash_fragment:Qb,alphahash_pars_fragment:eE,alphamap_fragment:tE,alphamap_pars_fragment:nE,alphatest_fragment:iE,alphatest_pars_fragment:rE,aomap_fragment:sE,aomap_pars_fragment:oE,batching_pars_vertex:aE,batching_vertex:lE,begin_vertex:cE,beginnormal_vertex:uE,bsdfs:hE,iridescence_fragment:fE,bumpmap_pars_fragment:dE,clipping_planes_fragment:pE,clipping_planes_pars_fragment:mE,clipping_planes_pars_vertex:gE,clipping_planes_vertex:_E,color_fragment:vE,color_pars_fragment:xE,color_pars_vertex:yE,color_vertex:SE,common:ME,defaultnormal_vertex:bE,displacementmap_pars_vertex:EE,displacementmap_vertex:wE,emissivemap_fragment:AE,emissivemap_pars_fragment:TE,colorspace_fragment:RE,colorspace_pars_fragment:CE,envmap_fragment:PE,envmap_common_pars_fragment:LE,envmap_pars_fragment:DE,envmap_pars_vertex:IE,envmap_physical_pars_fragment:WE,envmap_vertex:NE,fog_vertex:UE,fog_pars_vertex:OE,fog_fragment:FE,fog_pars_fragment:kE,gradientmap_pars_fragment:BE,lightmap_pars_fragment:zE,lights_lambert_fragment:HE,lights_lambert_pars_fragment:GE,lights_pars_begin:VE,lights_toon_fragment:XE,lights_toon_pars_fragment:YE,lights_phong_fragment:qE,lights_phong_pars_fragment:$E,lights_physical_fragment:ZE,lights_physical_pars_fragment:KE,lights_fragment_begin:JE,lights_fragment_maps:jE,lights_fragment_end:QE,lightprobes_pars_fragment:ew,logdepthbuf_fragment:tw,logdepthbuf_pars_fragment:nw,logdepthbuf_pars_vertex:iw,logdepthbuf_vertex:rw,map_fragment:sw,map_pars_fragment:ow,map_particle_fragment:aw,map_particle_pars_fragment:lw,metalnessmap_fragment:cw,metalnessmap_pars_fragment:uw,morphinstance_vertex:hw,morphcolor_vertex:fw,morphnormal_vertex:dw,morphtarget_pars_vertex:pw,morphtarget_vertex:mw,normal_fragment_begin:gw,normal_fragment_maps:_w,normal_pars_fragment:vw,normal_pars_vertex:xw,normal_vertex:yw,normalmap_pars_fragment:Sw,clearcoat_normal_fragment_begin:Mw,clearcoat_normal_fragment_maps:bw,clearcoat_pars_fragment:Ew,iridescence_pars_fragment:ww,opaque_fragment:Aw,packing:Tw,premultiplied_alpha_fragment:Rw,project_vertex:Cw,dithering_fragment:Pw,dithering_pars_fragment:Lw,roughnessmap_fragment:Dw,roughnessmap_pars_fragment:Iw,shadowmap_pars_fragment:Nw,shadowmap_pars_vertex:Uw,shadowmap_vertex:Ow,shadowmask_pars_fragment:Fw,skinbase_vertex:kw,skinning_pars_vertex:Bw,skinning_vertex:zw,skinnormal_vertex:Hw,specularmap_fragment:Gw,specularmap_pars_fragment:Vw,tonemapping_fragment:Ww,tonemapping_pars_fragment:Xw,transmission_fragment:Yw,transmission_pars_fragment:qw,uv_pars_fragment:$w,uv_pars_vertex:Zw,uv_vertex:Kw,worldpos_vertex:Jw,background_vert:jw,background_frag:Qw,backgroundCube_vert:e1,backgroundCube_frag:t1,cube_vert:n1,cube_frag:i1,depth_vert:r1,depth_frag:s1,distance_vert:o1,distance_frag:a1,equirect_vert:l1,equirect_frag:c1,linedashed_vert:u1,linedashed_frag:h1,meshbasic_vert:f1,meshbasic_frag:d1,meshlambert_vert:p1,meshlambert_frag:m1,meshmatcap_vert:g1,meshmatcap_frag:_1,meshnormal_vert:v1,meshnormal_frag:x1,meshphong_vert:y1,meshphong_frag:S1,meshphysical_vert:M1,meshphysical_frag:b1,meshtoon_vert:E1,meshtoon_frag:w1,points_vert:A1,points_frag:T1,shadow_vert:R1,shadow_frag:C1,sprite_vert:P1,sprite_frag:L1},De={common:{diffuse:{value:new ft(16777215)},opacity:{value:1},map:{value:null},mapTransform:{value:new at},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0}},specularmap:{specularMap:{value:null},specularMapTransform:{value:new at}},envmap:{envMap:{value:null},envMapRotation:{value:new at},reflectivity:{value:1},ior:{value:1.5},refractionRatio:{value:.98},dfgLUT:{value:null}},aomap:{aoMap:{value:null},aoMapIntensity:{value:1},aoMapTransform:{value:new at}},lightmap:{lightMap:{value:null},lightMapIntensity:{value:1},lightMapTransform:{value:new at}},bumpmap:{bumpMap:{value:null},bumpMapTransform:{value:new at},bumpScale:{value:1}},normalmap:{normalMap:{value:null},normalMapTransform:{value:new at},normalScale:{value:new Ue(1,1)}},displacementmap:{displacementMap:{value:null},displacementMapTransform:{value:new at},displacementScale:{value:1},displacementBias:{value:0}},emissivemap:{emissiveMap:{value:null},emissiveMapTransform:{value:new at}},metalnessmap:{metalnessMap:{value:null},metalnessMapTransform:{value:new at}},roughnessmap:{roughnessMap:{value:null},roughnessMapTransform:{value:new at}},gradientmap:{gradientMap:{value:null}},fog:{fogDensity:{value:25e-5},fogNear:{value:1},fogFar:{value:2e3},fogColor:{value:new ft(16777215)}},lights:{ambientLightColor:{value:[]},lightProbe:{value:[]},sunLights:{value:[],properties:{direction:{},color:{}}},sunLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},sunShadowMatrix:{value:[]},sunShadowCascade:{value:[]},directionalLights:{value:[],properties:{direction:{},color:{}}},directionalLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},directionalShadowMatrix:{value:[]},spotLights:{value:[],properties:{color:{},position:{},direction:{},distance:{},coneCos:{},penumbraCos:{},decay:{}}},spotLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{}}},spotLightMap:{value:[]},spotLightMatrix:{value:[]},pointLights:{value:[],properties:{color:{},position:{},decay:{},distance:{}}},pointLightShadows:{value:[],properties:{shadowIntensity:1,shadowBias:{},shadowNormalBias:{},shadowRadius:{},shadowMapSize:{},shadowCameraNear:{},shadowCameraFar:{}}},pointShadowMatrix:{value:[]},hemisphereLights:{value:[],properties:{direction:{},skyColor:{},groundColor:{}}},rectAreaLights:{value:[],properties:{color:{},position:{},width:{},height:{}}},ltc_1:{value:null},ltc_2:{value:null},probesSH:{value:[]},probesMin:{value:[]},probesMax:{value:[]},probesResolution:{value:[]}},points:{diffuse:{value:new ft(16777215)},opacity:{value:1},size:{value:1},scale:{value:1},map:{value:null},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0},uvTransform:{value:new at}},sprite:{diffuse:{value:new ft(16777215)},opacity:{value:1},center:{value:new Ue(.5,.5)},rotation:{value:0},map:{value:null},mapTransform:{value:new at},alphaMap:{value:null},alphaMapTransform:{value:new at},alphaTest:{value:0}}},li={basic:{uniforms:ti([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.fog]),vertexShader:ut.meshbasic_vert,fragmentShader:ut.meshbasic_frag},lambert:{uniforms:ti([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.fog,De.lights,{emissive:{value:new ft(0)},envMapIntensity:{value:1}}]),vertexShader:ut.meshlambert_vert,fragmentShader:ut.meshlambert_frag},phong:{uniforms:ti([De.common,De.specularmap,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.fog,De.lights,{emissive:{value:new ft(0)},specular:{value:new ft(1118481)},shininess:{value:30},envMapIntensity:{value:1}}]),vertexShader:ut.meshphong_vert,fragmentShader:ut.meshphong_frag},standard:{uniforms:ti([De.common,De.envmap,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.roughnessmap,De.metalnessmap,De.fog,De.lights,{emissive:{value:new ft(0)},roughness:{value:1},metalness:{value:0},envMapIntensity:{value:1}}]),vertexShader:ut.meshphysical_vert,fragmentShader:ut.meshphysical_frag},toon:{uniforms:ti([De.common,De.aomap,De.lightmap,De.emissivemap,De.bumpmap,De.normalmap,De.displacementmap,De.gradientmap,De.fog,De.lights,{emissive:{value:new ft(0)}}]),vertexShader:ut.meshtoon_vert,fragmentShader:ut.meshtoon_frag},matcap:{uniforms:ti([De.common,De.bumpmap,De.normalmap,De.displacementmap,De.fog,{matcap:{value:null}}]),vertexShader:ut.meshmatcap_vert,fragmentShader:ut.meshmatcap_frag},points:{uniforms:ti([De.points,De.fog]),vertexShader:ut.points_vert,fragmentShader:ut.points_frag},dashed:{uniforms:ti([De.common,De.fog,{scale:{value:1},dashSize:{value:1},totalSize:{value:2}}]),vertexShader:ut.linedashed_vert,fragmentShader:ut.linedashed_frag},depth:{uniforms:ti([De.common,De.displacementmap]),vertexShader:ut.depth_vert,fragmentShader:ut.depth_frag},normal:{uniforms:ti([De.common,De.bumpmap,De.normalmap,De.displacementmap,{opacity:{value:1}}]),vertexShader:ut.meshnormal_vert,fragmentShader:ut.meshnormal_frag},sprite:{uniforms:ti([De.sprite,De.fog]),vertexShader:ut.sprite_vert,fragmentShader:ut.sprite_frag},background:{uniforms:{uvTransform:{value:new at},t2D:{value:null},backgroundIntensity:{value:1}},vertexShader:ut.background_vert,fragmentShader:ut.background_frag},backgroundCube:{uniforms:{envMap:{value:null},backgroundBlurriness:{value:0},backgroundIntensity:{value:1},backgroundRotation:{value:new at}},vertexShader:ut.backgroundCube_vert,fragmentShader:ut.backgroundCube_frag},cube:{uniforms:{tCube:{value:null},tFlip:{value:-1},opacity:{value:1}},vertexShader:ut.cube_vert,fragmentShader:ut.cube_frag},equirect:{uniforms:{tEquirect:{value:null}},vertexShader:ut.equirect_vert,fragmentShader:ut.equirect_frag},distance:{uniforms:ti([De.common,De.displacementmap,{referencePosition:{value:new H},nearDistance:{value:1},farDistance:{value:1e3}}]),vertexShader:ut.distance_vert,fragmentShader:ut.distance_frag},shadow:{uniforms:ti([De.lights,De.fog,{color:{value:new ft(0)},opacity:{value:1}}]),vertexShader:ut.shadow_vert,fragmentShader:ut.shadow_frag}};li.physical={uniforms:ti([li.standard.uniforms,{clearcoat:{value:0},clearcoatMap:{value:null},clearcoatMapTransform:{value:new at},clearcoatNormalMap:{value:null},clearcoatNormalMapTransform:{value:new at},clearcoatNormalScale:{value:new Ue(1,1)},clearcoatRoughness:{value:0},clearcoatRoughnessMap:{value:null},clearcoatRoughnessMapTransform:{value:new at},diffuseRoughness:{value:0},diffuseRoughnessMap:{value:null},diffuseRoughnessMapTransform:{value:new at},dispersion:{value:0},retroreflectivity:{value:0},iridescence:{value:0},iridescenceMap:{value:null},iridescenceMapTransform:{value:new at},iridescenceIOR:{value:1.3},iridescenceThicknessMinimum:{value:100},iridescenceThicknessMaximum:{value:400},iridescenceThicknessMap:{value:null},iridescenceThicknessMapTransform:{value:new at},sheen:{value:0},sheenColor:{value:new ft(0)},sheenColorMap:{value:null},sheenColorMapTransform:{value:new at},sheenRoughness:{value:1},sheenRoughnessMap:{value:null},sheenRoughnessMapTransform:{value:new at},transmission:{value:0},transmissionMap:{value:null},transmissionMapTransform:{value:new at},transmissionSamplerSize:{value:new Ue},transmissionSamplerMap:{value:null},thickness:{value:0},thicknessMap:{value:null},thicknessMapTransform:{value:new at},attenuationDistance:{value:0},attenuationColor:{value:new ft(0)},specularColor:{value:new ft(1,1,1)},specularColorMap:{value:null},specularColorMapTransform:{value:new at},specularIntensity:{value:1},specularIntensityMap:{value:null},specularIntensityMapTransform:{value:new at},anisotropyVector:{value:new Ue},anisotropyMap:{value:null},anisotropyMapTransform:{value:new at}}]),vertexShader:ut.meshphysical_vert,fragmentShader:ut.meshphysical_frag};const Ll={r:0,b:0,g:0},D1=new St,fv=new at;fv.set(-1,0,0,0,1,0,0,0,1);function I1(i,e,t,n,r,s){const o=new ft(0);let a=r===!0?0:1,c,l,h=null,d=0,f=null;function p(M){let S=M.isScene===!0?M.background:null;if(S&&S.isTexture){const b=M.backgroundBlurriness>0;S=e.get(S,b)}return S}function m(M){let S=!1;const b=p(M);b===null?g(o,a):b&&b.isColor&&(g(b,1),S=!0);const C=i.xr.getEnvironmentBlendMode();C==="additive"?t.buffers.color.setClear(0,0,0,1,s):C==="alpha-blend"&&t.buffers.color.setClear(0,0,0,0,s),(i.autoClear||S)&&(t.buffers.depth.setTest(!0),t.buffers.depth.setMask(!0),t.buffers.color.setMask(!0),i.clear(i.autoClearColor,i.autoClearDepth,i.autoClearStencil))}function E(M,S){const b=p(S);b&&b.isCubeTexture?(l===void 0&&(l=new Ne(new rn(1,1,1),new is({name:"BackgroundCubeMaterial",uniforms:To(li.backgroundCube.uniforms),vertexShader:li.backgroundCube.vertexShader,fragmentShader:li.backgroundCube.fragmentShader,side:ui,depthTest:!1,depthWrite:!1,fog:!1,allowOverride:!1})),l.geometry.deleteAttribute("normal"),l.geometry.deleteAttribute("uv"),l.onBeforeRender=function(C,R,v){this.matrixWorld.copyPosition(v.matrixWorld)},Object.defineProperty(l.material,"envMap",{get:function(){return this.uniforms.envMap.value}}),n.update(l)),l.material.uniforms.envMap.value=b,l.material.uniforms.backgroundBlurriness.value=S.backgroundBlurriness,l.material.uniforms.backgroundIntensity.value=S.backgroundIntensity,l.material.uniforms.backgroundRotation.value.setFromMatrix4(D1.makeRotationFromEuler(S.backgroundRotation)).transpose(),b.isRenderTargetTexture===!1&&l.material.uniforms.backgroundRotation.value.premultiply(fv),l.material.toneMapped=yt.getTransfer(b.colorSpace)!==Ft,(h!==b||d!==b.version||f!==i.toneMapping)&&(l.material.needsUpdate=!0,h=b,d=b.version,f=i.toneMapping),l.layers.enableAll(),M.unshift(l,l.geometry,l.material,0,0,null)):b&&b.isTexture&&(c===void 0&&(c=new Ne(new Ts(2,2),new is({name:"BackgroundMaterial",uniforms:To(li.background.uniforms),vertexShader:li.background.vertexShader,fragmentShader:li.background.fragmentShader,side:Es,depthTest:!1,depthWrite:!1,fog:!1,allowOverride:!1})),c.geometry.deleteAttribute("normal"),Object.defineProperty(c.material,"map",{get:function(){return this.uniforms.t2D.value}}),n.update(c)),c.material.uniforms.t2D.value=b,c.material.uniforms.backgroundIntensity.value=S.backgroundIntensity,c.material.toneMapped=yt.getTransfer(b.colorSpace)!==Ft,b.matrixAutoUpdate===!0&&b.updateMatrix(),c.material.uniforms.uvTransform.value.copy(b.matrix),(h!==b||d!==b.version||f!==i.toneMapping)&&(c.material.needsUpdate=!0,h=b,d=b.version,f=i.toneMapping),c.layers.enableAll(),M.unshift(c,c.geometry,c.material,0,0,null))}function g(M,S){M.getRGB(Ll,ov(i)),t.buffers.color.setClear(Ll.r,Ll.g,Ll.b,S,s)}function _(){l!==void 0&&(l.geometry.dispose(),l.material.dispose(),l=void 0),c!==void 0&&(c.geometry.dispose(),c.material.dispose(),c=void 0)}return{getClearColor:function(){return o},setClearColor:function(M,S=1){o.set(M),a=S,g(o,a)},getClearAlpha:function(){return a},setClearAlpha:function(M){a=M,g(o,a)},render:m,addToRenderList:E,dispose:_}}function N1(i,e){const t=i.getParameter(i.MAX_VERTEX_ATTRIBS),n={},r=f(null);let s=r,o=!1;function a(O,W,j,F,Y){let ie=!1;const $=d(O,F,j,W);s!==$&&(s=$,l(s.object)),ie=p(O,F,j,Y),ie&&m(O,F,j,Y),Y!==null&&e.update(Y,i.ELEMENT_ARRAY_BUFFER),(ie||o)&&(o=!1,b(O,W,j,F),Y!==null&&i.bindBuffer(i.ELEMENT_ARRAY_BUFFER,e.get(Y).buffer))}function c(){return i.createVertexArray()}function l(O){return i.bindVertexArray(O)}function h(O){return i.deleteVertexArray(O)}function d(O,W,j,F){const Y=F.wireframe===!0;let ie=n[W.id];ie===void 0&&(ie={},n[W.id]=ie);const $=O.isInstancedMesh===!0?O.id:0;let re=ie[$];re===void 0&&(re={},ie[$]=re);let ne=re[j.id];ne===void 0&&(ne={},re[j.id]=ne);let K=ne[Y];return K===void 0&&(K=f(c()),ne[Y]=K),K}function f(O){const W=[],j=[],F=[];for(let Y=0;Y<t;Y++)W[Y]=0,j[Y]=0,F[Y]=0;return{geometry:null,program:null,wireframe:!1,newAttributes:W,enabledAttributes:j,attributeDivisors:F,object:O,attributes:{},index:null}}function p(O,W,j,F){const Y=s.attributes,ie=W.attributes;let $=0;const re=j.getAttributes();for(const ne in re)if(re[ne].location>=0){const se=Y[ne];let de=ie[ne];if(de===void 0&&(ne==="instanceMatrix"&&O.instanceMatrix&&(de=O.instanceMatrix),ne==="instanceColor"&&O.instanceColor&&(de=O.instanceColor)),se===void 0||se.attribute!==de||de&&se.data!==de.data)return!0;$++}return s.attributesNum!==$||s.index!==F}function m(O,W,j,F){const Y={},ie=W.attributes;let $=0;const re=j.getAttributes();for(const ne in re)if(re[ne].location>=0){let se=ie[ne];se===void 0&&(ne==="instanceMatrix"&&O.instanceMatrix&&(se=O.instanceMatrix),ne==="instanceColor"&&O.instanceColor&&(se=O.instanceColor));const de={};de.attribute=se,se&&se.data&&(de.data=se.data),Y[ne]=de,$++}s.attributes=Y,s.attributesNum=$,s.index=F}function E(){const O=s.newAttributes;for(let W=0,j=O.length;W<j;W++)O[W]=0}function g(O){_(O,0)}function _(O,W){const j=s.newAttributes,F=s.enabledAttributes,Y=s.attributeDivisors;j[O]=1,F[O]===0&&(i.enableVertexAttribArray(O),F[O]=1),Y[O]!==W&&(i.vertexAttribDivisor(O,W),Y[O]=W)}function M(){const O=s.newAttributes,W=s.enabledAttributes;for(let j=0,F=W.length;j<F;j++)W[j]!==O[j]&&(i.disableVertexAttribArray(j),W[j]=0)}function S(O,W,j,F,Y,ie,$){$===!0?i.vertexAttribIPointer(O,W,j,Y,ie):i.vertexAttribPointer(O,W,j,F,Y,ie)}function b(O,W,j,F){E();const Y=F.attributes,ie=j.getAttributes(),$=W.defaultAttributeValues;for(const re in ie){const ne=ie[re];if(ne.location>=0){let K=Y[re];if(K===void 0&&(re==="instanceMatrix"&&O.instanceMatrix&&(K=O.instanceMatrix),re==="instanceColor"&&O.instanceColor&&(K=O.instanceColor)),K!==void 0){const se=K.normalized,de=K.itemSize,he=e.get(K);if(he===void 0)continue;const ae=he.buffer,_e=he.type,xe=he.bytesPerElement,me=_e===i.INT||_e===i.UNSIGNED_INT||K.gpuType===ed;if(K.isInterleavedBufferAttribute){const Me=K.data,ze=Me.isInterleavedBuffer===!0?Me.stride:Me.itemSize,tt=K.offset;if(Me.isInstancedInterleavedBuffer||Me.isInstancedBufferAttribute){for(let ke=0;ke<ne.locationSize;ke++)_(ne.location+ke,Me.meshPerAttribute);O.isInstancedMesh!==!0&&F._maxInstanceCount===void 0&&(F._maxInstanceCount=Me.meshPerAttribute*Me.count)}else for(let ke=0;ke<ne.locationSize;ke++)g(ne.location+ke);i.bindBuffer(i.ARRAY_BUFFER,ae);for(let ke=0;ke<ne.locationSize;ke++)S(ne.location+ke,de/ne.locationSize,_e,se,ze*xe,(tt+de/ne.locationSize*ke)*xe,me)}else{if(K.isInstancedBufferAttribute){for(let Me=0;Me<ne.locationSize;Me++)_(ne.location+Me,K.meshPerAttribute);O.isInstancedMesh!==!0&&F._maxInstanceCount===void 0&&(F._maxInstanceCount=K.meshPerAttribute*K.count)}else for(let Me=0;Me<ne.locationSize;Me++)g(ne.location+Me);i.bindBuffer(i.ARRAY_BUFFER,ae);for(let Me=0;Me<ne.locationSize;Me++)S(ne.location+Me,de/ne.locationSize,_e,se,de*xe,de/ne.locationSize*Me*xe,me)}}else if($!==void 0){const se=$[re];if(se!==void 0)switch(se.length){case 2:i.vertexAttrib2fv(ne.location,se);break;case 3:i.vertexAttrib3fv(ne.location,se);break;case 4:i.vertexAttrib4fv(ne.location,se);break;default:i.vertexAttrib1fv(ne.location,se)}}}}M()}function C(){B();for(const O in n){const W=n[O];for(const j in W){const F=W[j];for(const Y in F){const ie=F[Y];for(const $ in ie)h(ie[$].object),delete ie[$];delete F[Y]}}delete n[O]}}function R(O){if(n[O.id]===void 0)return;const W=n[O.id];for(const j in W){const F=W[j];for(const Y in F){const ie=F[Y];for(const $ in ie)h(ie[$].object),delete ie[$];delete F[Y]}}delete n[O.id]}function v(O){for(const W in n){const j=n[W];for(const F in j){const Y=j[F];if(Y[O.id]===void 0)continue;const ie=Y[O.id];for(const $ in ie)h(ie[$].object),delete ie[$];delete Y[O.id]}}}function A(O){for(const W in n){const j=n[W],F=O.isInstancedMesh===!0?O.id:0,Y=j[F];if(Y!==void 0){for(const ie in Y){const $=Y[ie];for(const re in $)h($[re].object),delete $[re];delete Y[ie]}delete j[F],Object.keys(j).length===0&&delete n[W]}}}function B(){D(),o=!0,s!==r&&(s=r,l(s.object))}function D(){r.geometry=null,r.program=null,r.wireframe=!1}return{setup:a,reset:B,resetDefaultState:D,dispose:C,releaseStatesOfGeometry:R,releaseStatesOfObject:A,releaseStatesOfProgram:v,initAttributes:E,enableAttribute:g,disableUnusedAttributes:M}}function U1(i,e,t){let n;function r(c){n=c}function s(c,l){i.drawArrays(n,c,l),t.update(l,n,1)}function o(c,l,h){h!==0&&(i.drawArraysInstanced(n,c,l,h),t.update(l,n,h))}function a(c,l,h){if(h===0)return;e.get("WEBGL_multi_draw").multiDrawArraysWEBGL(n,c,0,l,0,h);let f=0;for(let p=0;p<h;p++)f+=l[p];t.update(f,n,1)}this.setMode=r,this.render=s,this.renderInstances=o,this.renderMultiDraw=a}function O1(i,e,t,n){let r;function s(){if(r!==void 0)return r;if(e.has("EXT_texture_filter_anisotropic")===!0){const v=e.get("EXT_texture_filter_anisotropic");r=i.getParameter(v.MAX_TEXTURE_MAX_ANISOTROPY_EXT)}else r=0;return r}function o(v){return!(v!==or&&n.convert(v)!==i.getParameter(i.IMPLEMENTATION_COLOR_READ_FORMAT))}function a(v){const A=v===ur&&(e.has("EXT_color_buffer_half_float")||e.has("EXT_color_buffer_float"));return!(v!==xi&&v!==Vi&&!A&&n.convert(v)!==i.getParameter(i.IMPLEMENTATION_COLOR_READ_TYPE))}function c(v){if(v==="highp"){if(i.getShaderPrecisionFormat(i.VERTEX_SHADER,i.HIGH_FLOAT).precision>0&&i.getShaderPrecisionFormat(i.FRAGMENT_SHADER,i.HIGH_FLOAT).precision>0)return"highp";v="mediump"}return v==="mediump"&&i.getShaderPrecisionFormat(i.VERTEX_SHADER,i.MEDIUM_FLOAT).precision>0&&i.getShaderPrecisionFormat(i.FRAGMENT_SHADER,i.MEDIUM_FLOAT).precision>0?"mediump":"lowp"}let l=t.precision!==void 0?t.precision:"highp";const h=c(l);h!==l&&(Qe("WebGLRenderer:",l,"not supported, using",h,"instead."),l=h);const d=t.reversedDepthBuffer===!0&&e.has("EXT_clip_control"),f=t.logarithmicDepthBuffer===!0&&d===!1;t.reversedDepthBuffer===!0&&d===!1&&Qe("WebGLRenderer: Unable to use reversed depth buffer due to missing EXT_clip_control extension. Fallback to default depth buffer."),t.logarithmicDepthBuffer===!0&&d===!0&&Qe("WebGLRenderer: Logarithmic depth buffer is ignored when reversed depth buffer is enabled.");const p=i.getParameter(i.MAX_TEXTURE_IMAGE_UNITS),m=i.getParameter(i.MAX_VERTEX_TEXTURE_IMAGE_UNITS),E=i.getParameter(i.MAX_TEXTURE_SIZE),g=i.getParameter(i.MAX_CUBE_MAP_TEXTURE_SIZE),_=i.getParameter(i.MAX_VERTEX_ATTRIBS),M=i.getParameter(i.MAX_VERTEX_UNIFORM_VECTORS),S=i.getParameter(i.MAX_VARYING_VECTORS),b=i.getParameter(i.MAX_FRAGMENT_UNIFORM_VECTORS),C=i.getParameter(i.MAX_SAMPLES),R=i.getParameter(i.SAMPLES);return{isWebGL2:!0,getMaxAnisotropy:s,getMaxPrecision:c,textureFormatReadable:o,textureTypeReadable:a,precision:l,logarithmicDepthBuffer:f,reversedDepthBuffer:d,maxTextures:p,maxVertexTextures:m,maxTextureSize:E,maxCubemapSize:g,maxAttributes:_,maxVertexUniforms:M,maxVaryings:S,maxFragmentUniforms:b,maxSamples:C,samples:R}}function F1(i){const e=this;let t=null,n=0,r=!1,s=!1;const o=new br,a=new at,c={value:null,needsUpdate:!1};this.uniform=c,this.numPlanes=0,this.numIntersection=0,this.init=function(d,f){const p=d.length!==0||f||n!==0||r;return r=f,n=d.length,p},this.beginShadows=function(){s=!0,h(null)},this.endShadows=function(){s=!1},this.setGlobalState=function(d,f){t=h(d,f,0)},this.setState=function(d,f,p){const m=d.clippingPlanes,E=d.clipIntersection,g=d.clipShadows,_=i.get(d);if(!r||m===null||m.length===0||s&&!g)s?h(null):l();else{const M=s?0:n,S=M*4;let b=_.clippingState||null;c.value=b,b=h(m,f,S,p);for(let C=0;C!==S;++C)b[C]=t[C];_.clippingState=b,this.numIntersection=E?this.numPlanes:0,this.numPlanes+=M}};function l(){c.value!==t&&(c.value=t,c.needsUpdate=n>0),e.numPlanes=n,e.numIntersection=0}function h(d,f,p,m){const E=d!==null?d.length:0;let g=null;if(E!==0){if(g=c.value,m!==!0||g===null){const _=p+E*4,M=f.matrixWorldInverse;a.getNormalMatrix(M),(g===null||g.length<_)&&(g=new Float32Array(_));for(let S=0,b=p;S!==E;++S,b+=4)o.copy(d[S]).applyMatrix4(M,a),o.normal.toArray(g,b),g[b+3]=o.constant}c.value=g,c.needsUpdate=!0}return e.numPlanes=E,e.numIntersection=0,g}}class xd extends ar{constructor(e=1,t={}){super(e,e,t),this.isWebGLCubeRenderTarget=!0;const n={width:e,height:e,depth:1},r=[n,n,n,n,n,n];this.texture=new $_(r),this._setTextureOptions(t),this.texture.isRenderTargetTexture=!0}fromEquirectangularTexture(e,t){this.texture.type=t.type,this.texture.colorSpace=t.colorSpace,this.texture.generateMipmaps=t.generateMipmaps,this.texture.minFilter=t.minFilter,this.texture.magFilter=t.magFilter;const n={uniforms:{tEquirect:{value:null}},vertexShader:`

				varying vec3 vWorldDirection;

				vec3 transformDirection( in vec3 dir, in mat4 matrix ) {

					return normalize( ( matrix * vec4( dir, 0.0 ) ).xyz );

				}

				void main() {

					vWorldDirection = transformDirection( position, modelMatrix );

					#include <begin_vertex>
					#include <project_vertex>

				}
			`,fragmentShader:`

				uniform sampler2D tEquirect;

				varying vec3 vWorldDirection;

				#include <common>

				void main() {

					vec3 direction = normalize( vWorldDirection );

					vec2 sampleUV = equirectUv( direction );

					gl_FragColor = texture2D( tEquirect, sampleUV );

				}
			`},r=new rn(5,5,5),s=new is({name:"CubemapFromEquirect",uniforms:To(n.uniforms),vertexShader:n.vertexShader,fragmentShader:n.fragmentShader,side:ui,blending:go});s.uniforms.tEquirect.value=t;const o=new Ne(r,s),a=t.minFilter;return t.minFilter===Jr&&(t.minFilter=ci),new Rf(1,10,this).update(e,o),t.minFilter=a,o.geometry.dispose(),o.material.dispose(),this}clear(e,t=!0,n=!0,r=!0){const s=e.getRenderTarget();for(let o=0;o<6;o++)e.setRenderTarget(this,o),e.clear(t,n,r);e.setRenderTarget(s)}}const pg=256,k1=3,B1=20,dv=256,pv=16,z1=3,H1=new H,G1=new ft;class yc{constructor(e){this._renderer=e,this._cubeSize=0,this._sourceTarget=null,this._cubeCamera=new Rf(1,10,null),this._boxMesh=new Ne(new rn(5,5,5),null),this._cubemapMaterial=null,this._equirectMaterial=null,this._blurMaterial=null,this._ggxMaterial=null,this._integrationMaterial=null}fromScene(e,t=0,n=.1,r=100,s={}){const{size:o=256,position:a=H1}=s,c=this._renderer;this._setSize(o);const l=this._allocateTarget(),h=this._getSourceTarget(!0);t>0&&(h.texture.mipmapsAutoUpdate=!1);const d=c.autoClear,f=c.autoClearColor,p=c.autoClearDepth,m=c.autoClearStencil,E=e.background;c.autoClear=!0,c.autoClearColor=!0,c.autoClearDepth=!0,c.autoClearStencil=!0,E===null&&(e.background=c.getClearColor(G1));const g=new Rf(n,r,h);return g.position.copy(a),g.update(c,e),c.autoClear=d,c.autoClearColor=f,c.autoClearDepth=p,c.autoClearStencil=m,e.background=E,t>0&&(h.texture.mipmapsAutoUpdate=!0,this._blur(l,t)),this._applyPMREM(l),l}fromEquirectangular(e,t=null){return this._fromTexture(e,t)}fromCubemap(e,t=null){return this._fromTexture(e,t)}compileCubemapShader(){this._cubemapMaterial===null&&(this._cubemapMaterial=_g(),this._compileMaterial(this._cubemapMaterial))}compileEquirectangularShader(){this._equirectMaterial===null&&(this._equirectMaterial=gg(),this._compileMaterial(this._equirectMaterial))}dispose(){this._sourceTarget!==null&&this._sourceTarget.dispose(),this._cubemapMaterial!==null&&this._cubemapMaterial.dispose(),this._equirectMaterial!==null&&this._equirectMaterial.dispose(),this._blurMaterial!==null&&this._blurMaterial.dispose(),this._ggxMaterial!==null&&this._ggxMaterial.dispose(),this._integrationMaterial!==null&&this._integrationMaterial.dispose(),this._boxMesh.geometry.dispose()}static lodToRoughness(e,t){return t>0?1-Math.sqrt(1-e/t):0}_setSize(e){this._cubeSize=Math.max(pg,z_(e))}_fromTexture(e,t){e.mapping===bo||e.mapping===wa?this._setSize(e.image.length===0?pg:e.image[0].width||e.image[0].image.width):this._setSize(e.image.width/4);const n=t||this._allocateTarget();return this._textureToCubemap(e),this._applyPMREM(n),n}_allocateTarget(){const e=this._cubeSize,t=mg(e,!1,!1),n=Math.log2(e)-k1;for(let r=0;r<=n;r++)t.texture.mipmaps.push({width:e>>r,height:e>>r});return t.texture.name="PMREM",t.texture.isPMREMTexture=!0,t}_getSourceTarget(e=!1){const t=this._cubeSize,n=this._sourceTarget;return(n===null||n.width!==t||e&&n.depthBuffer===!1)&&(n!==null&&n.dispose(),this._sourceTarget=mg(t,!0,e)),this._sourceTarget}_compileMaterial(e){this._boxMesh.material=e,this._renderer.compile(this._boxMesh,this._cubeCamera.children[0])}_renderCube(e,t,n){const r=this._boxMesh,s=this._cubeCamera;r.material=n,s.renderTarget=e,s.activeMipmapLevel=t;const o=e.width>>t;e.viewport.set(0,0,o,o),s.update(this._renderer,r),e.viewport.set(0,0,e.width,e.height)}_textureToCubemap(e){let t;e.mapping===bo||e.mapping===wa?(this._cubemapMaterial===null&&(this._cubemapMaterial=_g()),t=this._cubemapMaterial,t.uniforms.flipEnvMap.value=e.isRenderTargetTexture===!1?-1:1):(this._equirectMaterial===null&&(this._equirectMaterial=gg()),t=this._equirectMaterial),t.uniforms.envMap.value=e,this._renderCube(this._getSourceTarget(),0,t)}_applyPMREM(e){this._ggxMaterial===null&&(this._ggxMaterial=V1(),this._integrationMaterial=W1());const t=this._cubeSize,n=e.texture.mipmaps.length-1,r=this._ggxMaterial.uniforms;r.envMap.value=this._sourceTarget.texture;const s=this._integrationMaterial.uniforms;s.envMap.value=this._sourceTarget.texture,s.sourceLod.value=Math.log2(t/pv);for(let o=0;o<=n;o++){const a=yc.lodToRoughness(o,n);if(o>n-z1)s.roughness.value=a,this._renderCube(e,o,this._integrationMaterial);else{const c=a>0?Math.log2(t)+.5*Math.log2(6/(dv*Math.pow(a,4)))+.5:0;r.roughness.value=a,r.lodBias.value=c,this._renderCube(e,o,this._ggxMaterial)}}}_blur(e,t){this._blurMaterial===null&&(this._blurMaterial=X1());const n=this._blurMaterial,r=n.uniforms,s=this._sourceTarget;r.sigma.value=Math.min(t,Math.PI)/Math.SQRT2,r.envMap.value=s.texture,this._renderCube(e,0,n),r.envMap.value=e.texture,this._renderCube(s,0,n)}}function mg(i,e,t){return new xd(i,{minFilter:Jr,generateMipmaps:e,type:ur,colorSpace:pc,depthBuffer:t})}function ka(i,e,t){return new is({name:i,uniforms:e,vertexShader:ut.cube_vert,fragmentShader:t,side:ui,blending:go,depthTest:!1,depthWrite:!1})}function V1(){return ka("PMREMGGXConvolution",{envMap:{value:null},roughness:{value:0},lodBias:{value:0}},`

		#define GGX_SAMPLES ${dv}u

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float roughness;
		uniform float lodBias;

		#include <common>

		// Van der Corput radical inverse
		float radicalInverse_VdC( uint bits ) {

			bits = ( bits << 16u ) | ( bits >> 16u );
			bits = ( ( bits & 0x55555555u ) << 1u ) | ( ( bits & 0xAAAAAAAAu ) >> 1u );
			bits = ( ( bits & 0x33333333u ) << 2u ) | ( ( bits & 0xCCCCCCCCu ) >> 2u );
			bits = ( ( bits & 0x0F0F0F0Fu ) << 4u ) | ( ( bits & 0xF0F0F0F0u ) >> 4u );
			bits = ( ( bits & 0x00FF00FFu ) << 8u ) | ( ( bits & 0xFF00FF00u ) >> 8u );
			return float( bits ) * 2.3283064365386963e-10; // / 0x100000000

		}

		// Hammersley sequence
		vec2 hammersley( uint i, uint N ) {

			return vec2( float( i ) / float( N ), radicalInverse_VdC( i ) );

		}

		void main() {

			vec3 N = normalize( vWorldDirection );

			// For very low roughness, just sample the environment directly
			if ( roughness < 0.001 ) {

				gl_FragColor = vec4( textureLod( envMap, N, 0.0 ).rgb, 1.0 );
				return;

			}

			float alpha = roughness * roughness;
			float alpha2 = alpha * alpha;

			// Tangent space basis for VNDF sampling
			vec3 up = abs( N.z ) < 0.999 ? vec3( 0.0, 0.0, 1.0 ) : vec3( 1.0, 0.0, 0.0 );
			vec3 tangent = normalize( cross( up, N ) );
			vec3 bitangent = cross( N, tangent );

			vec3 prefilteredColor = vec3( 0.0 );
			float totalWeight = 0.0;

			for ( uint i = 0u; i < GGX_SAMPLES; i ++ ) {

				vec2 Xi = hammersley( i, GGX_SAMPLES );

				// With V = N, sample the reflected direction directly.
				float invQ = 1.0 / ( 1.0 - Xi.x + alpha2 * Xi.x );
				float NdotL = ( 1.0 - Xi.x - alpha2 * Xi.x ) * invQ;

				if ( NdotL > 0.0 ) {

					float phi = 2.0 * PI * Xi.y;
					float sinTheta = 2.0 * alpha * sqrt( Xi.x * ( 1.0 - Xi.x ) ) * invQ;
					vec3 L = N * NdotL + ( tangent * cos( phi ) + bitangent * sin( phi ) ) * sinTheta;

					// Match the source mip to the sample's solid angle. The terms
					// independent of the sample are precomputed in lodBias.
					float d = alpha2 * invQ;
					float lod = max( log2( d ) + lodBias, 0.0 );

					// Weight by NdotL for the split-sum approximation
					prefilteredColor += textureLod( envMap, L, lod ).rgb * NdotL;
					totalWeight += NdotL;

				}

			}

			gl_FragColor = vec4( prefilteredColor / totalWeight, 1.0 );

		}
	`)}function W1(){return ka("PMREMGGXIntegration",{envMap:{value:null},roughness:{value:0},sourceLod:{value:0},sourceSize:{value:pv}},`

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float roughness;
		uniform float sourceLod;
		uniform int sourceSize;

		void main() {

			vec3 N = normalize( vWorldDirection );

			float alpha = roughness * roughness;
			float alpha2 = alpha * alpha;

			float texelSize = 2.0 / float( sourceSize );

			vec3 prefilteredColor = vec3( 0.0 );
			float totalWeight = 0.0;

			// Pair opposite texels: only the one in N's hemisphere contributes.
			for ( int face = 0; face < 3; face ++ ) {

				for ( int y = 0; y < sourceSize; y ++ ) {

					for ( int x = 0; x < sourceSize; x ++ ) {

						vec2 uv = ( vec2( x, y ) + 0.5 ) * texelSize - 1.0;
						vec3 texelDirection = face == 0 ? vec3( 1.0, uv ) : ( face == 1 ? vec3( uv.x, 1.0, uv.y ) : vec3( uv, 1.0 ) );

						float invDistance = inversesqrt( 1.0 + dot( uv, uv ) );
						float NdotL = dot( N, texelDirection );
						texelDirection *= NdotL < 0.0 ? - 1.0 : 1.0;
						NdotL = abs( NdotL ) * invDistance;

						// With V = N, NdotH squared is ( 1 + NdotL ) / 2. Common factors
						// in the GGX distribution and texel solid angle cancel when normalized.
						float d = 1.0 + alpha2 + ( alpha2 - 1.0 ) * NdotL;
						float weight = NdotL * invDistance * invDistance * invDistance / ( d * d );

						prefilteredColor += textureLod( envMap, texelDirection, sourceLod ).rgb * weight;
						totalWeight += weight;

					}

				}

			}

			gl_FragColor = vec4( prefilteredColor / totalWeight, 1.0 );

		}
	`)}function X1(){return ka("PMREMSphericalGaussianBlur",{envMap:{value:null},sigma:{value:0}},`

		#define SAMPLES ${B1}
		#define GOLDEN_ANGLE 2.39996322973

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float sigma;

		#include <common>

		void main() {

			vec3 outputDirection = normalize( vWorldDirection );

			vec3 up = abs( outputDirection.z ) < 0.999 ? vec3( 0.0, 0.0, 1.0 ) : vec3( 1.0, 0.0, 0.0 );
			vec3 tangent = normalize( cross( up, outputDirection ) );
			vec3 bitangent = cross( outputDirection, tangent );

			// Truncate the kernel at three standard deviations or at the antipode.
			float thetaMax = min( 3.0 * sigma, PI );
			float truncation = 1.0 - exp( - 0.5 * thetaMax * thetaMax / ( sigma * sigma ) );

			vec3 accumColor = vec3( 0.0 );
			float accumWeight = 0.0;

			for ( int i = 0; i < SAMPLES; i ++ ) {

				// Stratified inverse-CDF sampling of the Gaussian, placed on a golden-angle spiral.
				float stratum = ( float( i ) + 0.5 ) / float( SAMPLES );
				float theta = sigma * sqrt( - 2.0 * log( 1.0 - stratum * truncation ) );
				float phi = float( i ) * GOLDEN_ANGLE;

				vec3 offset = cos( phi ) * tangent + sin( phi ) * bitangent;
				vec3 sampleDirection = cos( theta ) * outputDirection + sin( theta ) * offset;

				// Correct the planar sample density to solid angle.
				float weight = sin( theta ) / theta;

				accumColor += weight * textureLod( envMap, sampleDirection, 0.0 ).rgb;
				accumWeight += weight;

			}

			gl_FragColor = vec4( accumColor / accumWeight, 1.0 );

		}
	`)}function gg(){return ka("PMREMEquirectangularToCubemap",{envMap:{value:null}},`

		varying vec3 vWorldDirection;

		uniform sampler2D envMap;

		#include <common>

		void main() {

			// Average four subpixel samples to preserve small, bright features.
			vec3 direction = normalize( vWorldDirection );
			vec3 dx = dFdx( direction ) * 0.25;
			vec3 dy = dFdy( direction ) * 0.25;

			vec3 color = textureLod( envMap, equirectUv( normalize( direction - dx - dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction + dx - dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction - dx + dy ) ), 0.0 ).rgb;
			color += textureLod( envMap, equirectUv( normalize( direction + dx + dy ) ), 0.0 ).rgb;
			gl_FragColor = vec4( color * 0.25, 1.0 );

		}
	`)}function _g(){return ka("PMREMCubemapToCubemap",{envMap:{value:null},flipEnvMap:{value:-1}},`

		varying vec3 vWorldDirection;

		uniform samplerCube envMap;
		uniform float flipEnvMap;

		void main() {

			gl_FragColor = vec4( textureCube( envMap, vec3( flipEnvMap * vWorldDirection.x, vWorldDirection.yz ) ).rgb, 1.0 );

		}
	`)}function Y1(i){let e=new WeakMap,t=new WeakMap,n=null;function r(f,p=!1){return f==null?null:p?o(f):s(f)}function s(f){if(f&&f.isTexture){const p=f.mapping;if(p===Lu||p===Du)if(e.has(f)){const m=e.get(f).texture;return a(m,f.mapping)}else{const m=f.image;if(m&&m.height>0){const E=new xd(m.height);return E.fromEquirectangularTexture(i,f),e.set(f,E),f.addEventListener("dispose",l),a(E.texture,f.mapping)}else return null}}return f}function o(f){if(f&&f.isTexture&&f.isPMREMTexture!==!0){const p=f.mapping,m=p===Lu||p===Du,E=p===bo||p===wa;if(m||E){let g=t.get(f);const _=g!==void 0?g.texture.pmremVersion:0;if(f.isRenderTargetTexture&&f.pmremVersion!==_)return n===null&&(n=new yc(i)),g=m?n.fromEquirectangular(f,g):n.fromCubemap(f,g),g.texture.pmremVersion=f.pmremVersion,t.set(f,g),g.texture;if(g!==void 0)return g.texture;{const M=f.image;return m&&M&&M.height>0||E&&M&&c(M)?(n===null&&(n=new yc(i)),g=m?n.fromEquirectangular(f):n.fromCubemap(f),g.texture.pmremVersion=f.pmremVersion,t.set(f,g),f.addEventListener("dispose",h),g.texture):null}}}return f}function a(f,p){return p===Lu?f.mapping=bo:p===Du&&(f.mapping=wa),f}function c(f){let p=0;const m=6;for(let E=0;E<m;E++)f[E]!==void 0&&p++;return p===m}function l(f){const p=f.target;p.removeEventListener("dispose",l);const m=e.get(p);m!==void 0&&(e.delete(p),m.dispose())}function h(f){const p=f.target;p.removeEventListener("dispose",h);const m=t.get(p);m!==void 0&&(t.delete(p),m.dispose())}function d(){e=new WeakMap,t=new WeakMap,n!==null&&(n.dispose(),n=null)}return{get:r,dispose:d}}function q1(i){const e={};function t(n){if(e[n]!==void 0)return e[n];const r=i.getExtension(n);return e[n]=r,r}return{has:function(n){return t(n)!==null},init:function(){t("EXT_color_buffer_float"),t("WEBGL_clip_cull_distance"),t("OES_texture_float_linear"),t("EXT_color_buffer_half_float"),t("WEBGL_multisampled_render_to_texture"),t("WEBGL_render_shared_exponent")},get:function(n){const r=t(n);return r===null&&Jl("WebGLRenderer: "+n+" extension not supported."),r}}}function $1(i,e,t,n){const r={},s=new WeakMap,o=new FinalizationRegistry(m=>delete r[m]);function a(m){c(m.target)}function c(m){m.index!==null&&e.remove(m.index);for(const g in m.attributes)e.remove(m.attributes[g]);m.removeEventListener("dispose",a),delete r[m.id],o.unregister(m);const E=s.get(m);E&&(e.remove(E),s.delete(m)),n.releaseStatesOfGeometry(m),m.isInstancedBufferGeometry===!0&&delete m._maxInstanceCount,t.memory.geometries--}function l(m,E){return r[E.id]!==void 0||(E.addEventListener("dispose",a),r[E.id]=new WeakRef(E),o.register(E,E.id,E),t.memory.geometries++),E}function h(m){const E=m.attributes;for(const g in E)e.update(E[g],i.ARRAY_BUFFER)}function d(m){const E=m.index,g=m.attributes.position;let _=0;if(g===void 0)return;const M=E!==null?E.array.length:g.array.length/3-1,S=g.count>=65535?X_:W_,b=new S(Math.ceil(M/3)*6,1),C=b.array;if(E!==null){const v=E.array;_=E.version;for(let A=0,B=0;A<M;A+=3){const D=v[A+0],O=v[A+1],W=v[A+2];C[B++]=D,C[B++]=O,C[B++]=O,C[B++]=W,C[B++]=W,C[B++]=D}}else{_=g.version;for(let v=0,A=0;v<M;v+=3){const B=v+0,D=v+1,O=v+2;C[A++]=B,C[A++]=D,C[A++]=D,C[A++]=O,C[A++]=O,C[A++]=B}}b.version=_;const R=s.get(m);R&&e.remove(R),s.set(m,b)}function f(m){const E=s.get(m);if(E){const g=m.index;g!==null&&E.version<g.version&&d(m)}else d(m);return s.get(m)}function p(){for(const m in r){const E=r[m].deref();E!==void 0&&c(E)}}return{get:l,update:h,getWireframeAttribute:f,dispose:p}}function Z1(i,e,t){let n;function r(d){n=d}let s,o;function a(d){s=d.type,o=d.bytesPerElement}function c(d,f){i.drawElements(n,f,s,d*o),t.update(f,n,1)}function l(d,f,p){p!==0&&(i.drawElementsInstanced(n,f,s,d*o,p),t.update(f,n,p))}function h(d,f,p){if(p===0)return;e.get("WEBGL_multi_draw").multiDrawElementsWEBGL(n,f,0,s,d,0,p);let E=0;for(let g=0;g<p;g++)E+=f[g];t.update(E,n,1)}this.setMode=r,this.setIndex=a,this.render=c,this.renderInstances=l,this.renderMultiDraw=h}function K1(i){const e={geometries:0,textures:0},t={frame:0,calls:0,triangles:0,points:0,lines:0};function n(s,o,a){switch(t.calls++,o){case i.TRIANGLES:t.triangles+=a*(s/3);break;case i.LINES:t.lines+=a*(s/2);break;case i.LINE_STRIP:t.lines+=a*(s-1);break;case i.LINE_LOOP:t.lines+=a*s;break;case i.POINTS:t.points+=a*s;break;default:wt("WebGLInfo: Unknown draw mode:",o);break}}function r(){t.calls=0,t.triangles=0,t.points=0,t.lines=0}return{memory:e,render:t,programs:null,autoReset:!0,reset:r,update:n}}function J1(i,e,t){const n=new WeakMap,r=new Wt;function s(o,a,c){const l=o.morphTargetInfluences,h=a.morphAttributes.position||a.morphAttributes.normal||a.morphAttributes.color,d=h!==void 0?h.length:0;let f=n.get(a);if(f===void 0||f.count!==d){let B=function(){v.dispose(),n.delete(a),a.removeEventListener("dispose",B)};f!==void 0&&f.texture.dispose();const p=a.morphAttributes.position!==void 0,m=a.morphAttributes.normal!==void 0,E=a.morphAttributes.color!==void 0,g=a.morphAttributes.position||[],_=a.morphAttributes.normal||[],M=a.morphAttributes.color||[];let S=0;p===!0&&(S=1),m===!0&&(S=2),E===!0&&(S=3);let b=a.attributes.position.count*S,C=1;b>e.maxTextureSize&&(C=Math.ceil(b/e.maxTextureSize),b=e.maxTextureSize);const R=new Float32Array(b*C*4*d),v=new G_(R,b,C,d);v.type=Vi,v.needsUpdate=!0;const A=S*4;for(let D=0;D<d;D++){const O=g[D],W=_[D],j=M[D],F=b*C*4*D;for(let Y=0;Y<O.count;Y++){const ie=Y*A;p===!0&&(r.fromBufferAttribute(O,Y),R[F+ie+0]=r.x,R[F+ie+1]=r.y,R[F+ie+2]=r.z,R[F+ie+3]=0),m===!0&&(r.fromBufferAttribute(W,Y),R[F+ie+4]=r.x,R[F+ie+5]=r.y,R[F+ie+6]=r.z,R[F+ie+7]=0),E===!0&&(r.fromBufferAttribute(j,Y),R[F+ie+8]=r.x,R[F+ie+9]=r.y,R[F+ie+10]=r.z,R[F+ie+11]=j.itemSize===4?r.w:1)}}f={count:d,texture:v,size:new Ue(b,C)},n.set(a,f),a.addEventListener("dispose",B)}if(o.isInstancedMesh===!0&&o.morphTexture!==null)c.getUniforms().setValue(i,"morphTexture",o.morphTexture,t);else{let p=0;for(let E=0;E<l.length;E++)p+=l[E];const m=a.morphTargetsRelative?1:1-p;c.getUniforms().setValue(i,"morphTargetBaseInfluence",m),c.getUniforms().setValue(i,"morphTargetInfluences",l)}c.getUniforms().setValue(i,"morphTargetsTexture",f.texture,t),c.getUniforms().setValue(i,"morphTargetsTextureSize",f.size)}return{update:s}}function j1(i,e,t,n,r){let s=new WeakMap;function o(l){const h=r.render.frame,d=l.geometry,f=e.get(l,d);if(s.get(f)!==h&&(e.update(f),s.set(f,h)),l.isInstancedMesh&&(l.hasEventListener("dispose",c)===!1&&l.addEventListener("dispose",c),s.get(l)!==h&&(t.update(l.instanceMatrix,i.ARRAY_BUFFER),l.instanceColor!==null&&t.update(l.instanceColor,i.ARRAY_BUFFER),s.set(l,h))),l.isSkinnedMesh){const p=l.skeleton;s.get(p)!==h&&(p.update(),s.set(p,h))}return f}function a(){s=new WeakMap}function c(l){const h=l.target;h.removeEventListener("dispose",c),n.releaseStatesOfObject(h),t.remove(h.instanceMatrix),h.instanceColor!==null&&t.remove(h.instanceColor)}return{update:o,dispose:a}}const Q1={[S_]:"LINEAR_TONE_MAPPING",[M_]:"REINHARD_TONE_MAPPING",[b_]:"CINEON_TONE_MAPPING",[E_]:"ACES_FILMIC_TONE_MAPPING",[A_]:"AGX_TONE_MAPPING",[T_]:"NEUTRAL_TONE_MAPPING",[w_]:"CUSTOM_TONE_MAPPING"};function eA(i,e,t,n,r,s){const o=new ar(e,t,{type:i,depthBuffer:r,stencilBuffer:s,samples:n?4:0,storeMultisampledDepthBuffer:!1,storeMultisampledStencilBuffer:!1,resolveDepthBuffer:!1,resolveStencilBuffer:!1});let a=null,c=null,l=null;const h=new Xt;h.setAttribute("position",new gt([-1,3,0,-1,-1,0,3,-1,0],3)),h.setAttribute("uv",new gt([0,2,0,0,2,0],2));const d=new Ub({uniforms:{tDiffuse:{value:null}},vertexShader:`
			precision highp float;

			uniform mat4 modelViewMatrix;
			uniform mat4 projectionMatrix;

			attribute vec3 position;
			attribute vec2 uv;

			varying vec2 vUv;

			void main() {
				vUv = uv;
				gl_Position = projectionMatrix * modelViewMatrix * vec4( position, 1.0 );
			}`,fragmentShader:`
			precision highp float;

			uniform sampler2D tDiffuse;

			varying vec2 vUv;

			#include <tonemapping_pars_fragment>
			#include <colorspace_pars_fragment>

			void main() {
				gl_FragColor = texture2D( tDiffuse, vUv );

				#ifdef LINEAR_TONE_MAPPING
					gl_FragColor.rgb = LinearToneMapping( gl_FragColor.rgb );
				#elif defined( REINHARD_TONE_MAPPING )
					gl_FragColor.rgb = ReinhardToneMapping( gl_FragColor.rgb );
				#elif defined( CINEON_TONE_MAPPING )
					gl_FragColor.rgb = CineonToneMapping( gl_FragColor.rgb );
				#elif defined( ACES_FILMIC_TONE_MAPPING )
					gl_FragColor.rgb = ACESFilmicToneMapping( gl_FragColor.rgb );
				#elif defined( AGX_TONE_MAPPING )
					gl_FragColor.rgb = AgXToneMapping( gl_FragColor.rgb );
				#elif defined( NEUTRAL_TONE_MAPPING )
					gl_FragColor.rgb = NeutralToneMapping( gl_FragColor.rgb );
				#elif defined( CUSTOM_TONE_MAPPING )
					gl_FragColor.rgb = CustomToneMapping( gl_FragColor.rgb );
				#endif

				#ifdef SRGB_TRANSFER
					gl_FragColor = sRGBTransferOETF( gl_FragColor );
				#endif
			}`,depthTest:!1,depthWrite:!1}),f=new Ne(h,d),p=new cv(-1,1,1,-1,0,1);let m=null,E=null,g=!1,_,M=null,S=[],b=!1;this.setSize=function(C,R){o.setSize(C,R),a!==null&&a.setSize(C,R),c!==null&&c.setSize(C,R);for(let v=0;v<S.length;v++){const A=S[v];A.setSize&&A.setSize(C,R)}},this.setEffects=function(C){S=C,b=S.length>0&&S[0].isRenderPass===!0;const R=o.width,v=o.height;S.length>0&&a===null&&(a=new ar(R,v,{type:ur,depthBuffer:!1,stencilBuffer:!1}),c=new ar(R,v,{type:ur,depthBuffer:!1,stencilBuffer:!1}));const A=r===!0&&S.some(B=>B.needsDepthTexture===!0);A!==(o.depthTexture!==null)&&(A===!0&&l===null&&(l=new wo(R,v),s===!0&&(l.format=jr,l.type=Eo)),o.dispose(),o.depthTexture=A?l:null,o.resolveDepthBuffer=A,o.storeMultisampledDepthBuffer=A);for(let B=0;B<S.length;B++){const D=S[B];D.setSize&&D.setSize(R,v),A&&D.needsDepthTexture===!0&&D.setDepthTexture&&D.setDepthTexture(l)}},this.begin=function(C,R){if(g||C.toneMapping===Rr&&S.length===0)return!1;if(M=R,R!==null){const v=R.width,A=R.height;(o.width!==v||o.height!==A)&&this.setSize(v,A)}return b===!1&&C.setRenderTarget(o),_=C.toneMapping,C.toneMapping=Rr,!0},this.hasRenderPass=function(){return b},this.end=function(C,R){C.toneMapping=_,g=!0;let v=o,A=a;for(let B=0;B<S.length;B++){const D=S[B];D.enabled!==!1&&(D.render(C,A,v,R),D.needsSwap!==!1&&(v=A,A=A===a?c:a))}if(m!==C.outputColorSpace||E!==C.toneMapping){m=C.outputColorSpace,E=C.toneMapping,d.defines={},yt.getTransfer(m)===Ft&&(d.defines.SRGB_TRANSFER="");const B=Q1[E];B&&(d.defines[B]=""),d.needsUpdate=!0}d.uniforms.tDiffuse.value=v.texture,C.setRenderTarget(M),C.render(f,p),M=null,g=!1},this.isCompositing=function(){return g},this.dispose=function(){o.dispose(),a!==null&&a.dispose(),c!==null&&c.dispose(),h.dispose(),d.dispose()}}const mv=new ii,gv=new wo(1,1),_v=new Z_(1),vv=new G_,xv=new DM,yv=new $_,vg=[],xg=[],yg=new Float32Array(16),Sg=new Float32Array(9),Mg=new Float32Array(4);function Lo(i,e,t){const n=i[0];if(n<=0||n>0)return i;const r=e*t;let s=vg[r];if(s===void 0&&(s=new Float32Array(r),vg[r]=s),e!==0){n.toArray(s,0);for(let o=1,a=0;o!==e;++o)a+=t,i[o].toArray(s,a)}return s}function Rn(i,e){if(i.length!==e.length)return!1;for(let t=0,n=i.length;t<n;t++)if(i[t]!==e[t])return!1;return!0}function Cn(i,e){for(let t=0,n=e.length;t<n;t++)i[t]=e[t]}function Uc(i,e){let t=xg[e];t===void 0&&(t=new Int32Array(e),xg[e]=t);for(let n=0;n!==e;++n)t[n]=i.allocateTextureUnit();return t}function tA(i,e){const t=this.cache;t[0]!==e&&(i.uniform1f(this.addr,e),t[0]=e)}function nA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2f(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(Rn(t,e))return;i.uniform2fv(this.addr,e),Cn(t,e)}}function iA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3f(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else if(e.r!==void 0)(t[0]!==e.r||t[1]!==e.g||t[2]!==e.b)&&(i.uniform3f(this.addr,e.r,e.g,e.b),t[0]=e.r,t[1]=e.g,t[2]=e.b);else{if(Rn(t,e))return;i.uniform3fv(this.addr,e),Cn(t,e)}}function rA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4f(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(Rn(t,e))return;i.uniform4fv(this.addr,e),Cn(t,e)}}function sA(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(Rn(t,e))return;i.uniformMatrix2fv(this.addr,!1,e),Cn(t,e)}else{if(Rn(t,n))return;Mg.set(n),i.uniformMatrix2fv(this.addr,!1,Mg),Cn(t,n)}}function oA(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(Rn(t,e))return;i.uniformMatrix3fv(this.addr,!1,e),Cn(t,e)}else{if(Rn(t,n))return;Sg.set(n),i.uniformMatrix3fv(this.addr,!1,Sg),Cn(t,n)}}function aA(i,e){const t=this.cache,n=e.elements;if(n===void 0){if(Rn(t,e))return;i.uniformMatrix4fv(this.addr,!1,e),Cn(t,e)}else{if(Rn(t,n))return;yg.set(n),i.uniformMatrix4fv(this.addr,!1,yg),Cn(t,n)}}function lA(i,e){const t=this.cache;t[0]!==e&&(i.uniform1i(this.addr,e),t[0]=e)}function cA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2i(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(Rn(t,e))return;i.uniform2iv(this.addr,e),Cn(t,e)}}function uA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3i(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else{if(Rn(t,e))return;i.uniform3iv(this.addr,e),Cn(t,e)}}function hA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4i(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(Rn(t,e))return;i.uniform4iv(this.addr,e),Cn(t,e)}}function fA(i,e){const t=this.cache;t[0]!==e&&(i.uniform1ui(this.addr,e),t[0]=e)}function dA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y)&&(i.uniform2ui(this.addr,e.x,e.y),t[0]=e.x,t[1]=e.y);else{if(Rn(t,e))return;i.uniform2uiv(this.addr,e),Cn(t,e)}}function pA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z)&&(i.uniform3ui(this.addr,e.x,e.y,e.z),t[0]=e.x,t[1]=e.y,t[2]=e.z);else{if(Rn(t,e))return;i.uniform3uiv(this.addr,e),Cn(t,e)}}function mA(i,e){const t=this.cache;if(e.x!==void 0)(t[0]!==e.x||t[1]!==e.y||t[2]!==e.z||t[3]!==e.w)&&(i.uniform4ui(this.addr,e.x,e.y,e.z,e.w),t[0]=e.x,t[1]=e.y,t[2]=e.z,t[3]=e.w);else{if(Rn(t,e))return;i.uniform4uiv(this.addr,e),Cn(t,e)}}function Oc(i){return i.version===0&&(i.compareFunction=F_,i.needsUpdate=!0),i}function gA(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r);let s;this.type===i.SAMPLER_2D_SHADOW?s=Oc(gv):s=mv,t.setTexture2D(e||s,r)}function _A(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r),t.setTexture3D(e||xv,r)}function vA(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r);let s;this.type===i.SAMPLER_CUBE_SHADOW?s=Oc(_v):s=yv,t.setTextureCube(e||s,r)}function xA(i,e,t){const n=this.cache,r=t.allocateTextureUnit();n[0]!==r&&(i.uniform1i(this.addr,r),n[0]=r),t.setTexture2DArray(e||vv,r)}function yA(i){switch(i){case 5126:return tA;case 35664:return nA;case 35665:return iA;case 35666:return rA;case 35674:return sA;case 35675:return oA;case 35676:return aA;case 5124:case 35670:return lA;case 35667:case 35671:return cA;case 35668:case 35672:return uA;case 35669:case 35673:return hA;case 5125:return fA;case 36294:return dA;case 36295:return pA;case 36296:return mA;case 35678:case 36198:case 36298:case 36306:case 35682:return gA;case 35679:case 36299:case 36307:return _A;case 35680:case 36300:case 36308:case 36293:return vA;case 36289:case 36303:case 36311:case 36292:return xA}}function SA(i,e){i.uniform1fv(this.addr,e)}function MA(i,e){const t=Lo(e,this.size,2);i.uniform2fv(this.addr,t)}function bA(i,e){const t=Lo(e,this.size,3);i.uniform3fv(this.addr,t)}function EA(i,e){const t=Lo(e,this.size,4);i.uniform4fv(this.addr,t)}function wA(i,e){const t=Lo(e,this.size,4);i.uniformMatrix2fv(this.addr,!1,t)}function AA(i,e){const t=Lo(e,this.size,9);i.uniformMatrix3fv(this.addr,!1,t)}function TA(i,e){const t=Lo(e,this.size,16);i.uniformMatrix4fv(this.addr,!1,t)}function RA(i,e){i.uniform1iv(this.addr,e)}function CA(i,e){i.uniform2iv(this.addr,e)}function PA(i,e){i.uniform3iv(this.addr,e)}function LA(i,e){i.uniform4iv(this.addr,e)}function DA(i,e){i.uniform1uiv(this.addr,e)}function IA(i,e){i.uniform2uiv(this.addr,e)}function NA(i,e){i.uniform3uiv(this.addr,e)}function UA(i,e){i.uniform4uiv(this.addr,e)}function OA(i,e,t){const n=this.cache,r=e.length,s=Uc(t,r);Rn(n,s)||(i.uniform1iv(this.addr,s),Cn(n,s));let o;this.type===i.SAMPLER_2D_SHADOW?o=Oc(gv):o=mv;for(let a=0;a!==r;++a)t.setTexture2D(e[a]||o,s[a])}function FA(i,e,t){const n=this.cache,r=e.length,s=Uc(t,r);Rn(n,s)||(i.uniform1iv(this.addr,s),Cn(n,s));for(let o=0;o!==r;++o)t.setTexture3D(e[o]||xv,s[o])}function kA(i,e,t){const n=this.cache,r=e.length,s=Uc(t,r);Rn(n,s)||(i.uniform1iv(this.addr,s),Cn(n,s));let o;this.type===i.SAMPLER_CUBE_SHADOW?o=Oc(_v):o=yv;for(let a=0;a!==r;++a)t.setTextureCube(e[a]||o,s[a])}function BA(i,e,t){const n=this.cache,r=e.length,s=Uc(t,r);Rn(n,s)||(i.uniform1iv(this.addr,s),Cn(n,s));for(let o=0;o!==r;++o)t.setTexture2DArray(e[o]||vv,s[o])}function zA(i){switch(i){case 5126:return SA;case 35664:return MA;case 35665:return bA;case 35666:return EA;case 35674:return wA;case 35675:return AA;case 35676:return TA;case 5124:case 35670:return RA;case 35667:case 35671:return CA;case 35668:case 35672:return PA;case 35669:case 35673:return LA;case 5125:return DA;case 36294:return IA;case 36295:return NA;case 36296:return UA;case 35678:case 36198:case 36298:case 36306:case 35682:return OA;case 35679:case 36299:case 36307:return FA;case 35680:case 36300:case 36308:case 36293:return kA;case 36289:case 36303:case 36311:case 36292:return BA}}class HA{constructor(e,t,n){this.id=e,this.addr=n,this.cache=[],this.type=t.type,this.setValue=yA(t.type)}}class GA{constructor(e,t,n){this.id=e,this.addr=n,this.cache=[],this.type=t.type,this.size=t.size,this.setValue=zA(t.type)}}class VA{constructor(e){this.id=e,this.seq=[],this.map={}}setValue(e,t,n){const r=this.seq;for(let s=0,o=r.length;s!==o;++s){const a=r[s];a.setValue(e,t[a.id],n)}}}const ch=/(\w+)(\])?(\[|\.)?/g;function bg(i,e){i.seq.push(e),i.map[e.id]=e}function WA(i,e,t){const n=i.name,r=n.length;for(ch.lastIndex=0;;){const s=ch.exec(n),o=ch.lastIndex;let a=s[1];const c=s[2]==="]",l=s[3];if(c&&(a=a|0),l===void 0||l==="["&&o+2===r){bg(t,l===void 0?new HA(a,i,e):new GA(a,i,e));break}else{let d=t.map[a];d===void 0&&(d=new VA(a),bg(t,d)),t=d}}}class jl{constructor(e,t){this.seq=[],this.map={};const n=e.getProgramParameter(t,e.ACTIVE_UNIFORMS);for(let o=0;o<n;++o){const a=e.getActiveUniform(t,o),c=e.getUniformLocation(t,a.name);WA(a,c,this)}const r=[],s=[];for(const o of this.seq)o.type===e.SAMPLER_2D_SHADOW||o.type===e.SAMPLER_CUBE_SHADOW||o.type===e.SAMPLER_2D_ARRAY_SHADOW?r.push(o):s.push(o);r.length>0&&(this.seq=r.concat(s))}setValue(e,t,n,r){const s=this.map[t];s!==void 0&&s.setValue(e,n,r)}setOptional(e,t,n){const r=t[n];r!==void 0&&this.setValue(e,n,r)}static upload(e,t,n,r){for(let s=0,o=t.length;s!==o;++s){const a=t[s],c=n[a.id];c.needsUpdate!==!1&&a.setValue(e,c.value,r)}}static seqWithValue(e,t){const n=[];for(let r=0,s=e.length;r!==s;++r){const o=e[r];o.id in t&&n.push(o)}return n}}function Eg(i,e,t){const n=i.createShader(e);return i.shaderSource(n,t),i.compileShader(n),n}const XA=37297;let YA=0;function qA(i,e){const t=i.split(`
`),n=[],r=Math.max(e-6,0),s=Math.min(e+6,t.length);for(let o=r;o<s;o++){const a=o+1;n.push(`${a===e?">":" "} ${a}: ${t[o]}`)}return n.join(`
`)}const wg=new at;function $A(i){yt._getMatrix(wg,yt.workingColorSpace,i);const e=`mat3( ${wg.elements.map(t=>t.toFixed(4))} )`;switch(yt.getTransfer(i)){case mc:return[e,"LinearTransferOETF"];case Ft:return[e,"sRGBTransferOETF"];default:return Qe("WebGLProgram: Unsupported color space: ",i),[e,"LinearTransferOETF"]}}function Ag(i,e,t){const n=i.getShaderParameter(e,i.COMPILE_STATUS),s=(i.getShaderInfoLog(e)||"").trim();if(n&&s==="")return"";const o=/ERROR: 0:(\d+)/.exec(s);if(o){const a=parseInt(o[1]);return t.toUpperCase()+`

`+s+`

`+qA(i.getShaderSource(e),a)}else return s}function ZA(i,e){const t=$A(e);return[`vec4 ${i}( vec4 value ) {`,`	return ${t[1]}( vec4( ${t[0]} * value.rgb, value.a ) );`,"}"].join(`
`)}const KA={[S_]:"Linear",[M_]:"Reinhard",[b_]:"Cineon",[E_]:"ACESFilmic",[A_]:"AgX",[T_]:"Neutral",[w_]:"Custom"};function JA(i,e){const t=KA[e];return t===void 0?(Qe("WebGLProgram: Unsupported toneMapping:",e),"vec3 "+i+"( vec3 color ) { return LinearToneMapping( color ); }"):"vec3 "+i+"( vec3 color ) { return "+t+"ToneMapping( color ); }"}const Dl=new H;function jA(){yt.getLuminanceCoefficients(Dl);const i=Dl.x.toFixed(4),e=Dl.y.toFixed(4),t=Dl.z.toFixed(4);return["float luminance( const in vec3 rgb ) {",`	const vec3 weights = vec3( ${i}, ${e}, ${t} );`,"	return dot( weights, rgb );","}"].join(`
`)}function QA(i){return[i.extensionClipCullDistance?"#extension GL_ANGLE_clip_cull_distance : require":"",i.extensionMultiDraw?"#extension GL_ANGLE_multi_draw : require":""].filter(la).join(`
`)}function eT(i){const e=[];for(const t in i){const n=i[t];n!==!1&&e.push("#define "+t+" "+n)}return e.join(`
`)}function tT(i,e){const t={},n=i.getProgramParameter(e,i.ACTIVE_ATTRIBUTES);for(let r=0;r<n;r++){const s=i.getActiveAttrib(e,r),o=s.name;let a=1;s.type===i.FLOAT_MAT2&&(a=2),s.type===i.FLOAT_MAT3&&(a=3),s.type===i.FLOAT_MAT4&&(a=4),t[o]={type:s.type,location:i.getAttribLocation(e,o),locationSize:a}}return t}function la(i){return i!==""}function Tg(i,e){const t=e.numSpotLightShadows+e.numSpotLightMaps-e.numSpotLightShadowsWithMaps;return i.replace(/NUM_SUN_LIGHTS/g,e.numSunLights).replace(/NUM_DIR_LIGHTS/g,e.numDirLights).replace(/NUM_SPOT_LIGHTS/g,e.numSpotLights).replace(/NUM_SPOT_LIGHT_MAPS/g,e.numSpotLightMaps).replace(/NUM_SPOT_LIGHT_COORDS/g,t).replace(/NUM_RECT_AREA_LIGHTS/g,e.numRectAreaLights).replace(/NUM_POINT_LIGHTS/g,e.numPointLights).replace(/NUM_HEMI_LIGHTS/g,e.numHemiLights).replace(/NUM_SUN_LIGHT_SHADOWS/g,e.numSunLightShadows).replace(/NUM_DIR_LIGHT_SHADOWS/g,e.numDirLightShadows).replace(/NUM_SPOT_LIGHT_SHADOWS_WITH_MAPS/g,e.numSpotLightShadowsWithMaps).replace(/NUM_SPOT_LIGHT_SHADOWS/g,e.numSpotLightShadows).replace(/NUM_POINT_LIGHT_SHADOWS/g,e.numPointLightShadows).replace(/NUM_LIGHT_PROBE_GRIDS/g,e.numLightProbeGrids)}function Rg(i,e){return i.replace(/NUM_CLIPPING_PLANES/g,e.numClippingPlanes).replace(/UNION_CLIPPING_PLANES/g,e.numClippingPlanes-e.numClipIntersection)}const nT=/^[ \t]*#include +<([\w\d./]+)>/gm;function Lf(i){return i.replace(nT,iT)}function iT(i,e){const t=ut[e];if(t===void 0)throw new Error("THREE.WebGLProgram: Can not resolve #include <"+e+">");return Lf(t)}const rT=/#pragma unroll_loop_start\s+for\s*\(\s*int\s+i\s*=\s*(\d+)\s*;\s*i\s*<\s*(\d+)\s*;\s*i\s*\+\+\s*\)\s*{([\s\S]+?)}\s+#pragma unroll_loop_end/g;function Cg(i){return i.replace(rT,sT)}function sT(i,e,t,n){let r="";for(let s=parseInt(e);s<parseInt(t);s++)r+=n.replace(/\[\s*i\s*\]/g,"[ "+s+" ]").replace(/UNROLLED_LOOP_INDEX/g,s);return r}function Pg(i){let e=`precision ${i.precision} float;
	precision ${i.precision} int;
	precision ${i.precision} sampler2D;
	precision ${i.precision} samplerCube;
	precision ${i.precision} sampler3D;
	precision ${i.precision} sampler2DArray;
	precision ${i.precision} sampler2DShadow;
	precision ${i.precision} samplerCubeShadow;
	precision ${i.precision} sampler2DArrayShadow;
	precision ${i.precision} isampler2D;
	precision ${i.precision} isampler3D;
	precision ${i.precision} isamplerCube;
	precision ${i.precision} isampler2DArray;
	precision ${i.precision} usampler2D;
	precision ${i.precision} usampler3D;
	precision ${i.precision} usamplerCube;
	precision ${i.precision} usampler2DArray;
	`;return i.precision==="highp"?e+=`
#define HIGH_PRECISION`:i.precision==="mediump"?e+=`
#define MEDIUM_PRECISION`:i.precision==="lowp"&&(e+=`
#define LOW_PRECISION`),e}const oT={[Yl]:"SHADOWMAP_TYPE_PCF",[oa]:"SHADOWMAP_TYPE_VSM"};function aT(i){return oT[i.shadowMapType]||"SHADOWMAP_TYPE_BASIC"}const lT={[wa]:"ENVMAP_MODE_REFRACTION"};function cT(i){return i.envMap===!1?"ENVMAP_MODE_REFLECTION":lT[i.envMapMode]||"ENVMAP_MODE_REFLECTION"}const uT={[Qf]:"ENVMAP_BLENDING_MULTIPLY",[JS]:"ENVMAP_BLENDING_MIX",[jS]:"ENVMAP_BLENDING_ADD"};function hT(i){return i.envMap===!1?"ENVMAP_BLENDING_NONE":uT[i.combine]||"ENVMAP_BLENDING_NONE"}function fT(i,e,t,n){const r=i.getContext(),s=t.defines;let o=t.vertexShader,a=t.fragmentShader;const c=aT(t),l=t.envMapPMREM===!0?"ENVMAP_TYPE_PMREM":"ENVMAP_TYPE_CUBE",h=cT(t),d=hT(t),f=QA(t),p=eT(s),m=r.createProgram();let E,g,_=t.glslVersion?"#version "+t.glslVersion+`
`:"";t.isRawShaderMaterial?(E=["#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p].filter(la).join(`
`),E.length>0&&(E+=`
`),g=["#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p].filter(la).join(`
`),g.length>0&&(g+=`
`)):(E=[Pg(t),"#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p,t.extensionClipCullDistance?"#define USE_CLIP_DISTANCE":"",t.batching?"#define USE_BATCHING":"",t.batchingColor?"#define USE_BATCHING_COLOR":"",t.instancing?"#define USE_INSTANCING":"",t.instancingColor?"#define USE_INSTANCING_COLOR":"",t.instancingMorph?"#define USE_INSTANCING_MORPH":"",t.useFog&&t.fog?"#define USE_FOG":"",t.useFog&&t.fogExp2?"#define FOG_EXP2":"",t.map?"#define USE_MAP":"",t.envMap?"#define USE_ENVMAP":"",t.envMap?"#define "+h:"",t.lightMap?"#define USE_LIGHTMAP":"",t.aoMap?"#define USE_AOMAP":"",t.bumpMap?"#define USE_BUMPMAP":"",t.normalMap?"#define USE_NORMALMAP":"",t.normalMapObjectSpace?"#define USE_NORMALMAP_OBJECTSPACE":"",t.normalMapTangentSpace?"#define USE_NORMALMAP_TANGENTSPACE":"",t.displacementMap?"#define USE_DISPLACEMENTMAP":"",t.emissiveMap?"#define USE_EMISSIVEMAP":"",t.anisotropy?"#define USE_ANISOTROPY":"",t.anisotropyMap?"#define USE_ANISOTROPYMAP":"",t.clearcoatMap?"#define USE_CLEARCOATMAP":"",t.clearcoatRoughnessMap?"#define USE_CLEARCOAT_ROUGHNESSMAP":"",t.clearcoatNormalMap?"#define USE_CLEARCOAT_NORMALMAP":"",t.diffuseRoughnessMap?"#define USE_DIFFUSE_ROUGHNESSMAP":"",t.iridescenceMap?"#define USE_IRIDESCENCEMAP":"",t.iridescenceThicknessMap?"#define USE_IRIDESCENCE_THICKNESSMAP":"",t.specularMap?"#define USE_SPECULARMAP":"",t.specularColorMap?"#define USE_SPECULAR_COLORMAP":"",t.specularIntensityMap?"#define USE_SPECULAR_INTENSITYMAP":"",t.roughnessMap?"#define USE_ROUGHNESSMAP":"",t.metalnessMap?"#define USE_METALNESSMAP":"",t.alphaMap?"#define USE_ALPHAMAP":"",t.alphaHash?"#define USE_ALPHAHASH":"",t.transmission?"#define USE_TRANSMISSION":"",t.transmissionMap?"#define USE_TRANSMISSIONMAP":"",t.thicknessMap?"#define USE_THICKNESSMAP":"",t.sheenColorMap?"#define USE_SHEEN_COLORMAP":"",t.sheenRoughnessMap?"#define USE_SHEEN_ROUGHNESSMAP":"",t.mapUv?"#define MAP_UV "+t.mapUv:"",t.alphaMapUv?"#define ALPHAMAP_UV "+t.alphaMapUv:"",t.lightMapUv?"#define LIGHTMAP_UV "+t.lightMapUv:"",t.aoMapUv?"#define AOMAP_UV "+t.aoMapUv:"",t.emissiveMapUv?"#define EMISSIVEMAP_UV "+t.emissiveMapUv:"",t.bumpMapUv?"#define BUMPMAP_UV "+t.bumpMapUv:"",t.normalMapUv?"#define NORMALMAP_UV "+t.normalMapUv:"",t.displacementMapUv?"#define DISPLACEMENTMAP_UV "+t.displacementMapUv:"",t.metalnessMapUv?"#define METALNESSMAP_UV "+t.metalnessMapUv:"",t.roughnessMapUv?"#define ROUGHNESSMAP_UV "+t.roughnessMapUv:"",t.anisotropyMapUv?"#define ANISOTROPYMAP_UV "+t.anisotropyMapUv:"",t.clearcoatMapUv?"#define CLEARCOATMAP_UV "+t.clearcoatMapUv:"",t.clearcoatNormalMapUv?"#define CLEARCOAT_NORMALMAP_UV "+t.clearcoatNormalMapUv:"",t.clearcoatRoughnessMapUv?"#define CLEARCOAT_ROUGHNESSMAP_UV "+t.clearcoatRoughnessMapUv:"",t.diffuseRoughnessMapUv?"#define DIFFUSE_ROUGHNESSMAP_UV "+t.diffuseRoughnessMapUv:"",t.iridescenceMapUv?"#define IRIDESCENCEMAP_UV "+t.iridescenceMapUv:"",t.iridescenceThicknessMapUv?"#define IRIDESCENCE_THICKNESSMAP_UV "+t.iridescenceThicknessMapUv:"",t.sheenColorMapUv?"#define SHEEN_COLORMAP_UV "+t.sheenColorMapUv:"",t.sheenRoughnessMapUv?"#define SHEEN_ROUGHNESSMAP_UV "+t.sheenRoughnessMapUv:"",t.specularMapUv?"#define SPECULARMAP_UV "+t.specularMapUv:"",t.specularColorMapUv?"#define SPECULAR_COLORMAP_UV "+t.specularColorMapUv:"",t.specularIntensityMapUv?"#define SPECULAR_INTENSITYMAP_UV "+t.specularIntensityMapUv:"",t.transmissionMapUv?"#define TRANSMISSIONMAP_UV "+t.transmissionMapUv:"",t.thicknessMapUv?"#define THICKNESSMAP_UV "+t.thicknessMapUv:"",t.vertexTangents&&t.flatShading===!1?"#define USE_TANGENT":"",t.vertexNormals?"#define HAS_NORMAL":"",t.vertexColors?"#define USE_COLOR":"",t.vertexAlphas?"#define USE_COLOR_ALPHA":"",t.vertexUv1s?"#define USE_UV1":"",t.vertexUv2s?"#define USE_UV2":"",t.vertexUv3s?"#define USE_UV3":"",t.pointsUvs?"#define USE_POINTS_UV":"",t.flatShading?"#define FLAT_SHADED":"",t.skinning?"#define USE_SKINNING":"",t.morphTargets?"#define USE_MORPHTARGETS":"",t.morphNormals&&t.flatShading===!1?"#define USE_MORPHNORMALS":"",t.morphColors?"#define USE_MORPHCOLORS":"",t.morphTargetsCount>0?"#define MORPHTARGETS_TEXTURE_STRIDE "+t.morphTextureStride:"",t.morphTargetsCount>0?"#define MORPHTARGETS_COUNT "+t.morphTargetsCount:"",t.doubleSided?"#define DOUBLE_SIDED":"",t.flipSided?"#define FLIP_SIDED":"",t.shadowMapEnabled?"#define USE_SHADOWMAP":"",t.shadowMapEnabled?"#define "+c:"",t.sizeAttenuation?"#define USE_SIZEATTENUATION":"",t.numLightProbes>0?"#define USE_LIGHT_PROBES":"",t.logarithmicDepthBuffer?"#define USE_LOGARITHMIC_DEPTH_BUFFER":"",t.reversedDepthBuffer?"#define USE_REVERSED_DEPTH_BUFFER":"","uniform mat4 modelMatrix;","uniform mat4 modelViewMatrix;","uniform mat4 projectionMatrix;","uniform mat4 viewMatrix;","uniform mat3 normalMatrix;","uniform vec3 cameraPosition;","uniform bool isOrthographic;","#ifdef USE_INSTANCING","	attribute mat4 instanceMatrix;","#endif","#ifdef USE_INSTANCING_COLOR","	attribute vec3 instanceColor;","#endif","#ifdef USE_INSTANCING_MORPH","	uniform sampler2D morphTexture;","#endif","attribute vec3 position;","attribute vec3 normal;","attribute vec2 uv;","#ifdef USE_UV1","	attribute vec2 uv1;","#endif","#ifdef USE_UV2","	attribute vec2 uv2;","#endif","#ifdef USE_UV3","	attribute vec2 uv3;","#endif","#ifdef USE_TANGENT","	attribute vec4 tangent;","#endif","#if defined( USE_COLOR_ALPHA )","	attribute vec4 color;","#elif defined( USE_COLOR )","	attribute vec3 color;","#endif","#ifdef USE_SKINNING","	attribute vec4 skinIndex;","	attribute vec4 skinWeight;","#endif",`
`].filter(la).join(`
`),g=[Pg(t),"#define SHADER_TYPE "+t.shaderType,"#define SHADER_NAME "+t.shaderName,p,t.useFog&&t.fog?"#define USE_FOG":"",t.useFog&&t.fogExp2?"#define FOG_EXP2":"",t.alphaToCoverage?"#define ALPHA_TO_COVERAGE":"",t.map?"#define USE_MAP":"",t.matcap?"#define USE_MATCAP":"",t.envMap?"#define USE_ENVMAP":"",t.envMap?"#define "+l:"",t.envMap?"#define "+h:"",t.envMap?"#define "+d:"",t.envMapPMREM?"#define ENVMAP_MAX_LOD "+t.envMapMaxLod+".0":"",t.envMapPMREM?"#define ENVMAP_SIZE "+t.envMapSize+".0":"",t.lightMap?"#define USE_LIGHTMAP":"",t.aoMap?"#define USE_AOMAP":"",t.bumpMap?"#define USE_BUMPMAP":"",t.normalMap?"#define USE_NORMALMAP":"",t.normalMapObjectSpace?"#define USE_NORMALMAP_OBJECTSPACE":"",t.normalMapTangentSpace?"#define USE_NORMALMAP_TANGENTSPACE":"",t.packedNormalMap?"#define USE_PACKED_NORMALMAP":"",t.emissiveMap?"#define USE_EMISSIVEMAP":"",t.anisotropy?"#define USE_ANISOTROPY":"",t.anisotropyMap?"#define USE_ANISOTROPYMAP":"",t.clearcoat?"#define USE_CLEARCOAT":"",t.clearcoatMap?"#define USE_CLEARCOATMAP":"",t.clearcoatRoughnessMap?"#define USE_CLEARCOAT_ROUGHNESSMAP":"",t.clearcoatNormalMap?"#define USE_CLEARCOAT_NORMALMAP":"",t.diffuseRoughness?"#define USE_DIFFUSE_ROUGHNESS":"",t.diffuseRoughnessMap?"#define USE_DIFFUSE_ROUGHNESSMAP":"",t.dispersion?"#define USE_DISPERSION":"",t.retroreflection?"#define USE_RETROREFLECTION":"",t.iridescence?"#define USE_IRIDESCENCE":"",t.iridescenceMap?"#define USE_IRIDESCENCEMAP":"",t.iridescenceThicknessMap?"#define USE_IRIDESCENCE_THICKNESSMAP":"",t.specularMap?"#define USE_SPECULARMAP":"",t.specularColorMap?"#define USE_SPECULAR_COLORMAP":"",t.specularIntensityMap?"#define USE_SPECULAR_INTENSITYMAP":"",t.roughnessMap?"#define USE_ROUGHNESSMAP":"",t.metalnessMap?"#define USE_METALNESSMAP":"",t.alphaMap?"#define USE_ALPHAMAP":"",t.alphaTest?"#define USE_ALPHATEST":"",t.alphaHash?"#define USE_ALPHAHASH":"",t.sheen?"#define USE_SHEEN":"",t.sheenColorMap?"#define USE_SHEEN_COLORMAP":"",t.sheenRoughnessMap?"#define USE_SHEEN_ROUGHNESSMAP":"",t.transmission?"#define USE_TRANSMISSION":"",t.transmissionMap?"#define USE_TRANSMISSIONMAP":"",t.thicknessMap?"#define USE_THICKNESSMAP":"",t.vertexTangents&&t.flatShading===!1?"#define USE_TANGENT":"",t.vertexColors||t.instancingColor?"#define USE_COLOR":"",t.vertexAlphas||t.batchingColor?"#define USE_COLOR_ALPHA":"",t.vertexUv1s?"#define USE_UV1":"",t.vertexUv2s?"#define USE_UV2":"",t.vertexUv3s?"#define USE_UV3":"",t.pointsUvs?"#define USE_POINTS_UV":"",t.gradientMap?"#define USE_GRADIENTMAP":"",t.flatShading?"#define FLAT_SHADED":"",t.doubleSided?"#define DOUBLE_SIDED":"",t.flipSided?"#define FLIP_SIDED":"",t.shadowMapEnabled?"#define USE_SHADOWMAP":"",t.shadowMapEnabled?"#define "+c:"",t.premultipliedAlpha?"#define PREMULTIPLIED_ALPHA":"",t.numLightProbes>0?"#define USE_LIGHT_PROBES":"",t.decodeVideoTexture?"#define DECODE_VIDEO_TEXTURE":"",t.decodeVideoTextureEmissive?"#define DECODE_VIDEO_TEXTURE_EMISSIVE":"",t.logarithmicDepthBuffer?"#define USE_LOGARITHMIC_DEPTH_BUFFER":"",t.reversedDepthBuffer?"#define USE_REVERSED_DEPTH_BUFFER":"","uniform mat4 viewMatrix;","uniform vec3 cameraPosition;","uniform bool isOrthographic;",t.toneMapping!==Rr?"#define TONE_MAPPING":"",t.toneMapping!==Rr?ut.tonemapping_pars_fragment:"",t.toneMapping!==Rr?JA("toneMapping",t.toneMapping):"",t.dithering?"#define DITHERING":"",t.opaque?"#define OPAQUE":"",ut.colorspace_pars_fragment,ZA("linearToOutputTexel",t.outputColorSpace),jA(),t.useDepthPacking?"#define DEPTH_PACKING "+t.depthPacking:"",`
`].filter(la).join(`
`)),o=Lf(o),o=Tg(o,t),o=Rg(o,t),a=Lf(a),a=Tg(a,t),a=Rg(a,t),o=Cg(o),a=Cg(a),t.isRawShaderMaterial!==!0&&(_=`#version 300 es
`,E=[f,"#define attribute in","#define varying out","#define texture2D texture"].join(`
`)+`
`+E,g=["#define varying in",t.glslVersion===vm?"":"layout(location = 0) out highp vec4 pc_fragColor;",t.glslVersion===vm?"":"#define gl_FragColor pc_fragColor","#define gl_FragDepthEXT gl_FragDepth","#define texture2D texture","#define textureCube texture","#define texture2DProj textureProj","#define texture2DLodEXT textureLod","#define texture2DProjLodEXT textureProjLod","#define textureCubeLodEXT textureLod","#define texture2DGradEXT textureGrad","#define texture2DProjGradEXT textureProjGrad","#define textureCubeGradEXT textureGrad"].join(`
`)+`
`+g);const M=_+E+o,S=_+g+a,b=Eg(r,r.VERTEX_SHADER,M),C=Eg(r,r.FRAGMENT_SHADER,S);r.attachShader(m,b),r.attachShader(m,C),t.index0AttributeName!==void 0?r.bindAttribLocation(m,0,t.index0AttributeName):t.hasPositionAttribute===!0&&r.bindAttribLocation(m,0,"position"),r.linkProgram(m);function R(D){if(i.debug.checkShaderErrors){const O=r.getProgramInfoLog(m)||"",W=r.getShaderInfoLog(b)||"",j=r.getShaderInfoLog(C)||"",F=O.trim(),Y=W.trim(),ie=j.trim();let $=!0,re=!0;if(r.getProgramParameter(m,r.LINK_STATUS)===!1)if($=!1,typeof i.debug.onShaderError=="function")i.debug.onShaderError(r,m,b,C);else{const ne=Ag(r,b,"vertex"),K=Ag(r,C,"fragment");wt("WebGLProgram: Shader Error "+r.getError()+" - VALIDATE_STATUS "+r.getProgramParameter(m,r.VALIDATE_STATUS)+`

Material Name: `+D.name+`
Material Type: `+D.type+`

Program Info Log: `+F+`
`+ne+`
`+K)}else F!==""?Qe("WebGLProgram: Program Info Log:",F):(Y===""||ie==="")&&(re=!1);re&&(D.diagnostics={runnable:$,programLog:F,vertexShader:{log:Y,prefix:E},fragmentShader:{log:ie,prefix:g}})}r.deleteShader(b),r.deleteShader(C),v=new jl(r,m),A=tT(r,m)}let v;this.getUniforms=function(){return v===void 0&&R(this),v};let A;this.getAttributes=function(){return A===void 0&&R(this),A};let B=t.rendererExtensionParallelShaderCompile===!1;return this.isReady=function(){return B===!1&&(B=r.getProgramParameter(m,XA)),B},this.destroy=function(){n.releaseStatesOfProgram(this),r.deleteProgram(m),this.program=void 0},this.type=t.shaderType,this.name=t.shaderName,this.id=YA++,this.cacheKey=e,this.usedTimes=1,this.program=m,this.vertexShader=b,this.fragmentShader=C,this}let dT=0;class pT{constructor(){this.shaderCache=new Map,this.materialCache=new Map}update(e,t,n){const r=this._getShaderCacheForMaterial(e);return r.has(t)===!1&&(r.add(t),t.usedTimes++),r.has(n)===!1&&(r.add(n),n.usedTimes++),this}remove(e){const t=this.materialCache.get(e);for(const n of t)n.usedTimes--,n.usedTimes===0&&this.shaderCache.delete(n.code);return this.materialCache.delete(e),this}getVertexShaderStage(e){return this._getShaderStage(e.vertexShader)}getFragmentShaderStage(e){return this._getShaderStage(e.fragmentShader)}dispose(){this.shaderCache.clear(),this.materialCache.clear()}_getShaderCacheForMaterial(e){const t=this.materialCache;let n=t.get(e);return n===void 0&&(n=new Set,t.set(e,n)),n}_getShaderStage(e){const t=this.shaderCache;let n=t.get(e);return n===void 0&&(n=new mT(e),t.set(e,n)),n}}class mT{constructor(e){this.id=dT++,this.code=e,this.usedTimes=0}}function gT(i){return i===ws||i===fc||i===dc}function _T(i,e,t,n,r,s){const o=new hd,a=new pT,c=new Set,l=[],h=new Map,d=n.logarithmicDepthBuffer,f={MeshDepthMaterial:"depth",MeshDistanceMaterial:"distance",MeshNormalMaterial:"normal",MeshBasicMaterial:"basic",MeshLambertMaterial:"lambert",MeshPhongMaterial:"phong",MeshToonMaterial:"toon",MeshStandardMaterial:"physical",MeshPhysicalMaterial:"physical",MeshMatcapMaterial:"matcap",LineBasicMaterial:"basic",LineDashedMaterial:"dashed",PointsMaterial:"points",ShadowMaterial:"shadow",SpriteMaterial:"sprite"};function p(v){return c.add(v),v===0?"uv":`uv${v}`}function m(v,A,B,D,O,W){const j=D.fog,F=O.geometry,Y=v.isMeshStandardMaterial||v.isMeshLambertMaterial||v.isMeshPhongMaterial?D.environment:null,ie=v.isMeshStandardMaterial||v.isMeshLambertMaterial&&!v.envMap||v.isMeshPhongMaterial&&!v.envMap,$=e.get(v.envMap||Y,ie),re=f[v.type];let ne=n.precision;v.precision!==null&&(ne=n.getMaxPrecision(v.precision),ne!==v.precision&&Qe("WebGLProgram.getParameters:",v.precision,"not supported, using",ne,"instead."));const K=F.morphAttributes.position||F.morphAttributes.normal||F.morphAttributes.color,se=K!==void 0?K.length:0;let de=0;F.morphAttributes.position!==void 0&&(de=1),F.morphAttributes.normal!==void 0&&(de=2),F.morphAttributes.color!==void 0&&(de=3);let he,ae,_e,xe;if(re){const Pe=li[re];he=Pe.vertexShader,ae=Pe.fragmentShader}else{he=v.vertexShader,ae=v.fragmentShader;const Pe=a.getVertexShaderStage(v),lt=a.getFragmentShaderStage(v);a.update(v,Pe,lt),_e=Pe.id,xe=lt.id}const me=i.getRenderTarget(),Me=i.state.buffers.depth.getReversed(),ze=O.isInstancedMesh===!0,tt=O.isBatchedMesh===!0,ke=!!v.map,rt=!!v.matcap,Ye=!!$,Je=Ye&&$.isPMREMTexture===!0,Tt=!!v.aoMap,Rt=!!v.lightMap,It=!!v.bumpMap&&v.wireframe===!1,bt=!!v.normalMap,an=!!v.displacementMap,ht=!!v.emissiveMap,Yt=!!v.metalnessMap,Bt=!!v.roughnessMap,qt=v.anisotropy>0,X=v.clearcoat>0,Te=v.diffuseRoughness>0,Ke=v.dispersion>0,je=v.retroreflectivity>0,we=v.iridescence>0,Mt=v.sheen>0,Oe=v.transmission>0,$e=qt&&!!v.anisotropyMap,u=X&&!!v.clearcoatMap,y=X&&!!v.clearcoatNormalMap,x=X&&!!v.clearcoatRoughnessMap,N=Te&&!!v.diffuseRoughnessMap,U=we&&!!v.iridescenceMap,z=we&&!!v.iridescenceThicknessMap,Z=Mt&&!!v.sheenColorMap,V=Mt&&!!v.sheenRoughnessMap,q=!!v.specularMap,oe=!!v.specularColorMap,I=!!v.specularIntensityMap,Q=Oe&&!!v.transmissionMap,te=Oe&&!!v.thicknessMap,ye=!!v.gradientMap,pe=!!v.alphaMap,ve=v.alphaTest>0,Ee=!!v.alphaHash,Fe=!!v.extensions;let Se=Rr;v.toneMapped&&(me===null||me.isXRRenderTarget===!0)&&(Se=i.toneMapping);const We=Je?$.isCompressedCubeTexture?$.image[0].mipmaps:$.mipmaps:null,nt={shaderID:re,shaderType:v.type,shaderName:v.name,vertexShader:he,fragmentShader:ae,defines:v.defines,customVertexShaderID:_e,customFragmentShaderID:xe,isRawShaderMaterial:v.isRawShaderMaterial===!0,glslVersion:v.glslVersion,precision:ne,batching:tt,batchingColor:tt&&O._colorsTexture!==null,instancing:ze,instancingColor:ze&&O.instanceColor!==null,instancingMorph:ze&&O.morphTexture!==null,outputColorSpace:me===null?i.outputColorSpace:me.isXRRenderTarget===!0?me.texture.colorSpace:yt.workingColorSpace,alphaToCoverage:!!v.alphaToCoverage,map:ke,matcap:rt,envMap:Ye,envMapMode:Ye&&$.mapping,envMapPMREM:Je,envMapMaxLod:Je?We.length-1:null,envMapSize:Je?We[0].width:null,aoMap:Tt,lightMap:Rt,bumpMap:It,normalMap:bt,displacementMap:an,emissiveMap:ht,normalMapObjectSpace:bt&&v.normalMapType===tM,normalMapTangentSpace:bt&&v.normalMapType===Ef,packedNormalMap:bt&&v.normalMapType===Ef&&gT(v.normalMap.format),metalnessMap:Yt,roughnessMap:Bt,anisotropy:qt,anisotropyMap:$e,clearcoat:X,clearcoatMap:u,clearcoatNormalMap:y,clearcoatRoughnessMap:x,diffuseRoughness:Te,diffuseRoughnessMap:N,dispersion:Ke,retroreflection:je,iridescence:we,iridescenceMap:U,iridescenceThicknessMap:z,sheen:Mt,sheenColorMap:Z,sheenRoughnessMap:V,specularMap:q,specularColorMap:oe,specularIntensityMap:I,transmission:Oe,transmissionMap:Q,thicknessMap:te,gradientMap:ye,opaque:v.transparent===!1&&v.blending===ma&&v.alphaToCoverage===!1,alphaMap:pe,alphaTest:ve,alphaHash:Ee,combine:v.combine,mapUv:ke&&p(v.map.channel),aoMapUv:Tt&&p(v.aoMap.channel),lightMapUv:Rt&&p(v.lightMap.channel),bumpMapUv:It&&p(v.bumpMap.channel),normalMapUv:bt&&p(v.normalMap.channel),displacementMapUv:an&&p(v.displacementMap.channel),emissiveMapUv:ht&&p(v.emissiveMap.channel),metalnessMapUv:Yt&&p(v.metalnessMap.channel),roughnessMapUv:Bt&&p(v.roughnessMap.channel),anisotropyMapUv:$e&&p(v.anisotropyMap.channel),clearcoatMapUv:u&&p(v.clearcoatMap.channel),clearcoatNormalMapUv:y&&p(v.clearcoatNormalMap.channel),clearcoatRoughnessMapUv:x&&p(v.clearcoatRoughnessMap.channel),diffuseRoughnessMapUv:N&&p(v.diffuseRoughnessMap.channel),iridescenceMapUv:U&&p(v.iridescenceMap.channel),iridescenceThicknessMapUv:z&&p(v.iridescenceThicknessMap.channel),sheenColorMapUv:Z&&p(v.sheenColorMap.channel),sheenRoughnessMapUv:V&&p(v.sheenRoughnessMap.channel),specularMapUv:q&&p(v.specularMap.channel),specularColorMapUv:oe&&p(v.specularColorMap.channel),specularIntensityMapUv:I&&p(v.specularIntensityMap.channel),transmissionMapUv:Q&&p(v.transmissionMap.channel),thicknessMapUv:te&&p(v.thicknessMap.channel),alphaMapUv:pe&&p(v.alphaMap.channel),vertexTangents:!!F.attributes.tangent&&(bt||qt),vertexNormals:!!F.attributes.normal,vertexColors:v.vertexColors,vertexAlphas:v.vertexColors===!0&&!!F.attributes.color&&F.attributes.color.itemSize===4,pointsUvs:O.isPoints===!0&&!!F.attributes.uv&&(ke||pe),fog:!!j,useFog:v.fog===!0,fogExp2:!!j&&j.isFogExp2,flatShading:v.wireframe===!1&&(v.flatShading===!0||F.attributes.normal===void 0&&bt===!1&&(v.isMeshLambertMaterial||v.isMeshPhongMaterial||v.isMeshStandardMaterial||v.isMeshPhysicalMaterial)),sizeAttenuation:v.sizeAttenuation===!0,logarithmicDepthBuffer:d,reversedDepthBuffer:Me,skinning:O.isSkinnedMesh===!0,hasPositionAttribute:F.attributes.position!==void 0,morphTargets:F.morphAttributes.position!==void 0,morphNormals:F.morphAttributes.normal!==void 0,morphColors:F.morphAttributes.color!==void 0,morphTargetsCount:se,morphTextureStride:de,numSunLights:A.sun.length,numDirLights:A.directional.length,numPointLights:A.point.length,numSpotLights:A.spot.length,numSpotLightMaps:A.spotLightMap.length,numRectAreaLights:A.rectArea.length,numHemiLights:A.hemi.length,numSunLightShadows:A.sunShadowMap.length,numDirLightShadows:A.directionalShadowMap.length,numPointLightShadows:A.pointShadowMap.length,numSpotLightShadows:A.spotShadowMap.length,numSpotLightShadowsWithMaps:A.numSpotLightShadowsWithMaps,numLightProbes:A.numLightProbes,numLightProbeGrids:W.filter(Pe=>Pe.texture!==null).length,numClippingPlanes:s.numPlanes,numClipIntersection:s.numIntersection,dithering:v.dithering,shadowMapEnabled:i.shadowMap.enabled&&B.length>0,shadowMapType:i.shadowMap.type,toneMapping:Se,decodeVideoTexture:ke&&v.map.isVideoTexture===!0&&yt.getTransfer(v.map.colorSpace)===Ft,decodeVideoTextureEmissive:ht&&v.emissiveMap.isVideoTexture===!0&&yt.getTransfer(v.emissiveMap.colorSpace)===Ft,premultipliedAlpha:v.premultipliedAlpha,doubleSided:v.side===Ci,flipSided:v.side===ui,useDepthPacking:v.depthPacking>=0,depthPacking:v.depthPacking||0,index0AttributeName:v.index0AttributeName,extensionClipCullDistance:Fe&&v.extensions.clipCullDistance===!0&&t.has("WEBGL_clip_cull_distance"),extensionMultiDraw:(Fe&&v.extensions.multiDraw===!0||tt)&&t.has("WEBGL_multi_draw"),rendererExtensionParallelShaderCompile:t.has("KHR_parallel_shader_compile"),customProgramCacheKey:v.customProgramCacheKey()};return nt.vertexUv1s=c.has(1),nt.vertexUv2s=c.has(2),nt.vertexUv3s=c.has(3),c.clear(),nt}function E(v){const A=[];if(v.shaderID?A.push(v.shaderID):(A.push(v.customVertexShaderID),A.push(v.customFragmentShaderID)),v.defines!==void 0)for(const B in v.defines)A.push(B),A.push(v.defines[B]);return v.isRawShaderMaterial===!1&&(g(A,v),_(A,v),A.push(i.outputColorSpace)),A.push(v.customProgramCacheKey),A.join()}function g(v,A){v.push(A.precision),v.push(A.outputColorSpace),v.push(A.envMapMode),v.push(A.envMapPMREM),v.push(A.envMapMaxLod),v.push(A.envMapSize),v.push(A.mapUv),v.push(A.alphaMapUv),v.push(A.lightMapUv),v.push(A.aoMapUv),v.push(A.bumpMapUv),v.push(A.normalMapUv),v.push(A.displacementMapUv),v.push(A.emissiveMapUv),v.push(A.metalnessMapUv),v.push(A.roughnessMapUv),v.push(A.anisotropyMapUv),v.push(A.clearcoatMapUv),v.push(A.clearcoatNormalMapUv),v.push(A.clearcoatRoughnessMapUv),v.push(A.diffuseRoughnessMapUv),v.push(A.iridescenceMapUv),v.push(A.iridescenceThicknessMapUv),v.push(A.sheenColorMapUv),v.push(A.sheenRoughnessMapUv),v.push(A.specularMapUv),v.push(A.specularColorMapUv),v.push(A.specularIntensityMapUv),v.push(A.transmissionMapUv),v.push(A.thicknessMapUv),v.push(A.combine),v.push(A.fogExp2),v.push(A.sizeAttenuation),v.push(A.morphTargetsCount),v.push(A.numSunLights),v.push(A.numDirLights),v.push(A.numPointLights),v.push(A.numSpotLights),v.push(A.numSpotLightMaps),v.push(A.numHemiLights),v.push(A.numRectAreaLights),v.push(A.numSunLightShadows),v.push(A.numDirLightShadows),v.push(A.numPointLightShadows),v.push(A.numSpotLightShadows),v.push(A.numSpotLightShadowsWithMaps),v.push(A.numLightProbes),v.push(A.numLightProbeGrids),v.push(A.shadowMapType),v.push(A.toneMapping),v.push(A.numClippingPlanes),v.push(A.numClipIntersection),v.push(A.depthPacking)}function _(v,A){o.disableAll(),A.instancing&&o.enable(0),A.instancingColor&&o.enable(1),A.instancingMorph&&o.enable(2),A.matcap&&o.enable(3),A.envMap&&o.enable(4),A.normalMapObjectSpace&&o.enable(5),A.normalMapTangentSpace&&o.enable(6),A.clearcoat&&o.enable(7),A.iridescence&&o.enable(8),A.alphaTest&&o.enable(9),A.vertexColors&&o.enable(10),A.vertexAlphas&&o.enable(11),A.vertexUv1s&&o.enable(12),A.vertexUv2s&&o.enable(13),A.vertexUv3s&&o.enable(14),A.vertexTangents&&o.enable(15),A.anisotropy&&o.enable(16),A.alphaHash&&o.enable(17),A.batching&&o.enable(18),A.dispersion&&o.enable(19),A.retroreflection&&o.enable(24),A.diffuseRoughness&&o.enable(25),A.batchingColor&&o.enable(20),A.gradientMap&&o.enable(21),A.packedNormalMap&&o.enable(22),A.vertexNormals&&o.enable(23),v.push(o.mask),o.disableAll(),A.fog&&o.enable(0),A.useFog&&o.enable(1),A.flatShading&&o.enable(2),A.logarithmicDepthBuffer&&o.enable(3),A.reversedDepthBuffer&&o.enable(4),A.skinning&&o.enable(5),A.morphTargets&&o.enable(6),A.morphNormals&&o.enable(7),A.morphColors&&o.enable(8),A.premultipliedAlpha&&o.enable(9),A.shadowMapEnabled&&o.enable(10),A.doubleSided&&o.enable(11),A.flipSided&&o.enable(12),A.useDepthPacking&&o.enable(13),A.dithering&&o.enable(14),A.transmission&&o.enable(15),A.sheen&&o.enable(16),A.opaque&&o.enable(17),A.pointsUvs&&o.enable(18),A.decodeVideoTexture&&o.enable(19),A.decodeVideoTextureEmissive&&o.enable(20),A.alphaToCoverage&&o.enable(21),A.numLightProbeGrids>0&&o.enable(22),A.hasPositionAttribute&&o.enable(23),v.push(o.mask)}function M(v){const A=f[v.type];let B;if(A){const D=li[A];B=vd.clone(D.uniforms)}else B=v.uniforms;return B}function S(v,A){let B=h.get(A);return B!==void 0?++B.usedTimes:(B=new fT(i,A,v,r),l.push(B),h.set(A,B)),B}function b(v){if(--v.usedTimes===0){const A=l.indexOf(v);l[A]=l[l.length-1],l.pop(),h.delete(v.cacheKey),v.destroy()}}function C(v){a.remove(v)}function R(){a.dispose()}return{getParameters:m,getProgramCacheKey:E,getUniforms:M,acquireProgram:S,releaseProgram:b,releaseShaderCache:C,programs:l,dispose:R}}function vT(){let i=new WeakMap;function e(o){return i.has(o)}function t(o){let a=i.get(o);return a===void 0&&(a={},i.set(o,a)),a}function n(o){i.delete(o)}function r(o,a,c){i.get(o)[a]=c}function s(){i=new WeakMap}return{has:e,get:t,remove:n,update:r,dispose:s}}function xT(i,e){return i.groupOrder!==e.groupOrder?i.groupOrder-e.groupOrder:i.renderOrder!==e.renderOrder?i.renderOrder-e.renderOrder:i.material.id!==e.material.id?i.material.id-e.material.id:i.materialVariant!==e.materialVariant?i.materialVariant-e.materialVariant:i.z!==e.z?i.z-e.z:i.id-e.id}function Lg(i,e){return i.groupOrder!==e.groupOrder?i.groupOrder-e.groupOrder:i.renderOrder!==e.renderOrder?i.renderOrder-e.renderOrder:i.z!==e.z?e.z-i.z:i.id-e.id}function Dg(){const i=[];let e=0;const t=[],n=[],r=[];function s(){e=0,t.length=0,n.length=0,r.length=0}function o(f){let p=0;return f.isInstancedMesh&&(p+=2),f.isSkinnedMesh&&(p+=1),p}function a(f,p,m,E,g,_){let M=i[e];return M===void 0?(M={id:f.id,object:f,geometry:p,material:m,materialVariant:o(f),groupOrder:E,renderOrder:f.renderOrder,z:g,group:_},i[e]=M):(M.id=f.id,M.object=f,M.geometry=p,M.material=m,M.materialVariant=o(f),M.groupOrder=E,M.renderOrder=f.renderOrder,M.z=g,M.group=_),e++,M}function c(f,p,m,E,g,_,M){M.reversedDepth===!0&&(g=-g);const S=a(f,p,m,E,g,_);m.transmission>0?n.push(S):m.transparent===!0?r.push(S):t.push(S)}function l(f,p,m,E,g,_){const M=a(f,p,m,E,g,_);m.transmission>0?n.unshift(M):m.transparent===!0?r.unshift(M):t.unshift(M)}function h(f,p){t.length>1&&t.sort(f||xT),n.length>1&&n.sort(p||Lg),r.length>1&&r.sort(p||Lg)}function d(){for(let f=e,p=i.length;f<p;f++){const m=i[f];if(m.id===null)break;m.id=null,m.object=null,m.geometry=null,m.material=null,m.group=null}}return{opaque:t,transmissive:n,transparent:r,init:s,push:c,unshift:l,finish:d,sort:h}}function yT(){let i=new WeakMap;function e(n,r){const s=i.get(n);let o;return s===void 0?(o=new Dg,i.set(n,[o])):r>=s.length?(o=new Dg,s.push(o)):o=s[r],o}function t(){i=new WeakMap}return{get:e,dispose:t}}function ST(){const i={};return{get:function(e){if(i[e.id]!==void 0)return i[e.id];let t;switch(e.type){case"SunLight":case"DirectionalLight":t={direction:new H,color:new ft};break;case"SpotLight":t={position:new H,direction:new H,color:new ft,distance:0,coneCos:0,penumbraCos:0,decay:0};break;case"PointLight":t={position:new H,color:new ft,distance:0,decay:0};break;case"HemisphereLight":t={direction:new H,skyColor:new ft,groundColor:new ft};break;case"RectAreaLight":t={color:new ft,position:new H,halfWidth:new H,halfHeight:new H};break}return i[e.id]=t,t}}}function MT(){const i={};return{get:function(e){if(i[e.id]!==void 0)return i[e.id];let t;switch(e.type){case"SunLight":case"DirectionalLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new Ue};break;case"SpotLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new Ue};break;case"PointLight":t={shadowIntensity:1,shadowBias:0,shadowNormalBias:0,shadowRadius:1,shadowMapSize:new Ue,shadowCameraNear:1,shadowCameraFar:1e3};break}return i[e.id]=t,t}}}let bT=0;function ET(i,e){return(e.castShadow?2:0)-(i.castShadow?2:0)+(e.map?1:0)-(i.map?1:0)}function wT(i){const e=new ST,t=MT(),n={version:0,hash:{sunLength:-1,directionalLength:-1,pointLength:-1,spotLength:-1,rectAreaLength:-1,hemiLength:-1,numSunShadows:-1,numDirectionalShadows:-1,numPointShadows:-1,numSpotShadows:-1,numSpotMaps:-1,numLightProbes:-1},ambient:[0,0,0],probe:[],sun:[],sunShadow:[],sunShadowMap:[],sunShadowMatrix:[],sunShadowCascade:[],directional:[],directionalShadow:[],directionalShadowMap:[],directionalShadowMatrix:[],spot:[],spotLightMap:[],spotShadow:[],spotShadowMap:[],spotLightMatrix:[],rectArea:[],rectAreaLTC1:null,rectAreaLTC2:null,point:[],pointShadow:[],pointShadowMap:[],pointShadowMatrix:[],hemi:[],numSpotLightShadowsWithMaps:0,numLightProbes:0};for(let l=0;l<9;l++)n.probe.push(new H);const r=new H,s=new St,o=new St;function a(l){let h=0,d=0,f=0;for(let W=0;W<9;W++)n.probe[W].set(0,0,0);let p=0,m=0,E=0,g=0,_=0,M=0,S=0,b=0,C=0,R=0,v=0,A=0,B=0,D=0;l.sort(ET);for(let W=0,j=l.length;W<j;W++){const F=l[W],Y=F.color,ie=F.intensity,$=F.distance;let re=null;if(F.shadow&&F.shadow.map&&(F.shadow.map.texture.format===ws?re=F.shadow.map.texture:re=F.shadow.map.depthTexture||F.shadow.map.texture),F.isAmbientLight)h+=Y.r*ie,d+=Y.g*ie,f+=Y.b*ie;else if(F.isLightProbe){for(let ne=0;ne<9;ne++)n.probe[ne].addScaledVector(F.sh.coefficients[ne],ie);D++}else if(F.isSunLight){const ne=e.get(F);if(ne.color.copy(F.color).multiplyScalar(F.intensity),F.castShadow){const K=F.shadow,se=t.get(F);se.shadowIntensity=K.intensity,se.shadowBias=K.bias,se.shadowNormalBias=K.normalBias,se.shadowRadius=K.radius,se.shadowMapSize.copy(K.mapSize).multiply(K.getFrameExtents()),n.sunShadow[m]=se,n.sunShadowMap[m]=re;const de=K.getViewportCount();for(let he=0;he<de;he++)n.sunShadowMatrix[E+he]=K.getMatrix(he),n.sunShadowCascade[E+he]=K._cascadeData[he];E+=de,m++}n.sun[p]=ne,p++}else if(F.isDirectionalLight){const ne=e.get(F);if(ne.color.copy(F.color).multiplyScalar(F.intensity),F.castShadow){const K=F.shadow,se=t.get(F);se.shadowIntensity=K.intensity,se.shadowBias=K.bias,se.shadowNormalBias=K.normalBias,se.shadowRadius=K.radius,se.shadowMapSize=K.mapSize,n.directionalShadow[g]=se,n.directionalShadowMap[g]=re,n.directionalShadowMatrix[g]=F.shadow.matrix,C++}n.directional[g]=ne,g++}else if(F.isSpotLight){const ne=e.get(F);ne.position.setFromMatrixPosition(F.matrixWorld),ne.color.copy(Y).multiplyScalar(ie),ne.distance=$,ne.coneCos=Math.cos(F.angle),ne.penumbraCos=Math.cos(F.angle*(1-F.penumbra)),ne.decay=F.decay,n.spot[M]=ne;const K=F.shadow;if(F.map&&(n.spotLightMap[A]=F.map,A++,K.updateMatrices(F),F.castShadow&&B++),n.spotLightMatrix[M]=K.matrix,F.castShadow){const se=t.get(F);se.shadowIntensity=K.intensity,se.shadowBias=K.bias,se.shadowNormalBias=K.normalBias,se.shadowRadius=K.radius,se.shadowMapSize=K.mapSize,n.spotShadow[M]=se,n.spotShadowMap[M]=re,v++}M++}else if(F.isRectAreaLight){const ne=e.get(F);ne.color.copy(Y).multiplyScalar(ie),ne.halfWidth.set(F.width*.5,0,0),ne.halfHeight.set(0,F.height*.5,0),n.rectArea[S]=ne,S++}else if(F.isPointLight){const ne=e.get(F);if(ne.color.copy(F.color).multiplyScalar(F.intensity),ne.distance=F.distance,ne.decay=F.decay,F.castShadow){const K=F.shadow,se=t.get(F);se.shadowIntensity=K.intensity,se.shadowBias=K.bias,se.shadowNormalBias=K.normalBias,se.shadowRadius=K.radius,se.shadowMapSize=K.mapSize,se.shadowCameraNear=K.camera.near,se.shadowCameraFar=K.camera.far,n.pointShadow[_]=se,n.pointShadowMap[_]=re,n.pointShadowMatrix[_]=F.shadow.matrix,R++}n.point[_]=ne,_++}else if(F.isHemisphereLight){const ne=e.get(F);ne.skyColor.copy(F.color).multiplyScalar(ie),ne.groundColor.copy(F.groundColor).multiplyScalar(ie),n.hemi[b]=ne,b++}}S>0&&(i.has("OES_texture_float_linear")===!0?(n.rectAreaLTC1=De.LTC_FLOAT_1,n.rectAreaLTC2=De.LTC_FLOAT_2):(n.rectAreaLTC1=De.LTC_HALF_1,n.rectAreaLTC2=De.LTC_HALF_2)),n.ambient[0]=h,n.ambient[1]=d,n.ambient[2]=f;const O=n.hash;(O.sunLength!==p||O.directionalLength!==g||O.pointLength!==_||O.spotLength!==M||O.rectAreaLength!==S||O.hemiLength!==b||O.numSunShadows!==m||O.numDirectionalShadows!==C||O.numPointShadows!==R||O.numSpotShadows!==v||O.numSpotMaps!==A||O.numLightProbes!==D)&&(n.sun.length=p,n.directional.length=g,n.spot.length=M,n.rectArea.length=S,n.point.length=_,n.hemi.length=b,n.sunShadow.length=m,n.sunShadowMap.length=m,n.sunShadowMatrix.length=E,n.sunShadowCascade.length=E,n.directionalShadow.length=C,n.directionalShadowMap.length=C,n.directionalShadowMatrix.length=C,n.pointShadow.length=R,n.pointShadowMap.length=R,n.pointShadowMatrix.length=R,n.spotShadow.length=v,n.spotShadowMap.length=v,n.spotLightMatrix.length=v+A-B,n.spotLightMap.length=A,n.numSpotLightShadowsWithMaps=B,n.numLightProbes=D,O.sunLength=p,O.directionalLength=g,O.pointLength=_,O.spotLength=M,O.rectAreaLength=S,O.hemiLength=b,O.numSunShadows=m,O.numDirectionalShadows=C,O.numPointShadows=R,O.numSpotShadows=v,O.numSpotMaps=A,O.numLightProbes=D,n.version=bT++)}function c(l,h){let d=0,f=0,p=0,m=0,E=0,g=0;const _=h.matrixWorldInverse;for(let M=0,S=l.length;M<S;M++){const b=l[M];if(b.isSunLight){const C=n.sun[d];C.direction.setFromMatrixPosition(b.matrixWorld),C.direction.transformDirection(_),d++}else if(b.isDirectionalLight){const C=n.directional[f];C.direction.setFromMatrixPosition(b.matrixWorld),r.setFromMatrixPosition(b.target.matrixWorld),C.direction.sub(r),C.direction.transformDirection(_),f++}else if(b.isSpotLight){const C=n.spot[m];C.position.setFromMatrixPosition(b.matrixWorld),C.position.applyMatrix4(_),C.direction.setFromMatrixPosition(b.matrixWorld),r.setFromMatrixPosition(b.target.matrixWorld),C.direction.sub(r),C.direction.transformDirection(_),m++}else if(b.isRectAreaLight){const C=n.rectArea[E];C.position.setFromMatrixPosition(b.matrixWorld),C.position.applyMatrix4(_),o.identity(),s.copy(b.matrixWorld),s.premultiply(_),o.extractRotation(s),C.halfWidth.set(b.width*.5,0,0),C.halfHeight.set(0,b.height*.5,0),C.halfWidth.applyMatrix4(o),C.halfHeight.applyMatrix4(o),E++}else if(b.isPointLight){const C=n.point[p];C.position.setFromMatrixPosition(b.matrixWorld),C.position.applyMatrix4(_),p++}else if(b.isHemisphereLight){const C=n.hemi[g];C.direction.setFromMatrixPosition(b.matrixWorld),C.direction.transformDirection(_),g++}}}return{setup:a,setupView:c,state:n}}function Ig(i){const e=new wT(i),t=[],n=[],r=[];function s(d){h.camera=d,t.length=0,n.length=0,r.length=0}function o(d){d.isLightProbeGrid?r.push(d):t.push(d)}function a(d){n.push(d)}function c(){e.setup(t),r.sort((d,f)=>d.priority-f.priority||d.id-f.id)}function l(d){e.setupView(t,d)}const h={lightsArray:t,shadowsArray:n,lightProbeGridArray:r,camera:null,lights:e,transmissionRenderTarget:{},textureUnits:0};return{init:s,state:h,setupLights:c,setupLightsView:l,pushLight:o,pushShadow:a}}function AT(i){let e=new WeakMap;function t(r,s=0){const o=e.get(r);let a;return o===void 0?(a=new Ig(i),e.set(r,[a])):s>=o.length?(a=new Ig(i),o.push(a)):a=o[s],a}function n(){e=new WeakMap}return{get:t,dispose:n}}const TT=`void main() {
	gl_Position = vec4( position, 1.0 );
}`,RT=`uniform sampler2D shadow_pass;
uniform vec2 resolution;
uniform float radius;
void main() {
	const float samples = float( VSM_SAMPLES );
	float mean = 0.0;
	float squared_mean = 0.0;
	float uvStride = samples <= 1.0 ? 0.0 : 2.0 / ( samples - 1.0 );
	float uvStart = samples <= 1.0 ? 0.0 : - 1.0;
	for ( float i = 0.0; i < samples; i ++ ) {
		float uvOffset = uvStart + i * uvStride;
		#ifdef HORIZONTAL_PASS
			vec2 distribution = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( uvOffset, 0.0 ) * radius ) / resolution ).rg;
			mean += distribution.x;
			squared_mean += distribution.y * distribution.y + distribution.x * distribution.x;
		#else
			float depth = texture2D( shadow_pass, ( gl_FragCoord.xy + vec2( 0.0, uvOffset ) * radius ) / resolution ).r;
			mean += depth;
			squared_mean += depth * depth;
		#endif
	}
	mean = mean / samples;
	squared_mean = squared_mean / samples;
	float std_dev = sqrt( max( 0.0, squared_mean - mean * mean ) );
	gl_FragColor = vec4( mean, std_dev, 0.0, 1.0 );
}`,CT=[new H(1,0,0),new H(-1,0,0),new H(0,1,0),new H(0,-1,0),new H(0,0,1),new H(0,0,-1)],PT=[new H(0,-1,0),new H(0,-1,0),new H(0,0,1),new H(0,0,-1),new H(0,-1,0),new H(0,-1,0)],Ng=new St,Jo=new H,uh=new H;function LT(i,e,t){let n=new Ca;const r=new Ue,s=new Ue,o=new Wt,a=new Ob,c=new Fb,l={},h=t.maxTextureSize,d={[Es]:ui,[ui]:Es,[Ci]:Ci},f=new is({defines:{VSM_SAMPLES:8},uniforms:{shadow_pass:{value:null},resolution:{value:new Ue},radius:{value:4}},vertexShader:TT,fragmentShader:RT}),p=f.clone();p.defines.HORIZONTAL_PASS=1;const m=new Xt;m.setAttribute("position",new Di(new Float32Array([-1,-1,.5,3,-1,.5,-1,3,.5]),3));const E=new Ne(m,f),g=this;this.enabled=!1,this.autoUpdate=!0,this.needsUpdate=!1,this.type=Yl;let _=this.type;this.render=function(R,v,A){if(g.enabled===!1||g.autoUpdate===!1&&g.needsUpdate===!1||R.length===0)return;this.type===DS&&(Qe("WebGLShadowMap: PCFSoftShadowMap has been removed. Using PCFShadowMap instead."),this.type=Yl);const B=i.getRenderTarget(),D=i.getActiveCubeFace(),O=i.getActiveMipmapLevel(),W=i.state;W.setBlending(go),W.buffers.depth.getReversed()===!0?W.buffers.color.setClear(0,0,0,0):W.buffers.color.setClear(1,1,1,1),W.buffers.depth.setTest(!0),W.setScissorTest(!1);const j=_!==this.type;j&&v.traverse(function(F){F.material&&(Array.isArray(F.material)?F.material.forEach(Y=>Y.needsUpdate=!0):F.material.needsUpdate=!0)});for(let F=0,Y=R.length;F<Y;F++){const ie=R[F],$=ie.shadow;if($===void 0){Qe("WebGLShadowMap:",ie,"has no shadow.");continue}if($.autoUpdate===!1&&$.needsUpdate===!1)continue;r.copy($.mapSize);const re=$.getFrameExtents();r.multiply(re),s.copy($.mapSize),(r.x>h||r.y>h)&&(r.x>h&&(s.x=Math.floor(h/re.x),r.x=s.x*re.x,$.mapSize.x=s.x),r.y>h&&(s.y=Math.floor(h/re.y),r.y=s.y*re.y,$.mapSize.y=s.y));const ne=i.state.buffers.depth.getReversed();if($.camera._reversedDepth=ne,$.map===null||j===!0){if($.map!==null&&($.map.depthTexture!==null&&($.map.depthTexture.dispose(),$.map.depthTexture=null),$.map.dispose()),this.type===oa){if(ie.isPointLight){Qe("WebGLShadowMap: VSM shadow maps are not supported for PointLights. Use PCF or BasicShadowMap instead.");continue}$.map=new ar(r.x,r.y,{format:ws,type:ur,minFilter:ci,magFilter:ci,generateMipmaps:!1}),$.map.texture.name=ie.name+".shadowMap",$.map.depthTexture=new wo(r.x,r.y,Vi),$.map.depthTexture.name=ie.name+".shadowMapDepth",$.map.depthTexture.format=ns,$.map.depthTexture.compareFunction=null,$.map.depthTexture.minFilter=Vn,$.map.depthTexture.magFilter=Vn}else ie.isPointLight?($.map=new xd(r.x),$.map.depthTexture=new Z_(r.x,cr)):($.map=new ar(r.x,r.y),$.map.depthTexture=new wo(r.x,r.y,cr)),$.map.depthTexture.name=ie.name+".shadowMap",$.map.depthTexture.format=ns,this.type===Yl?($.map.depthTexture.compareFunction=ne?O_:U_,$.map.depthTexture.minFilter=ci,$.map.depthTexture.magFilter=ci):($.map.depthTexture.compareFunction=null,$.map.depthTexture.minFilter=Vn,$.map.depthTexture.magFilter=Vn);$.camera.updateProjectionMatrix()}$.map.isWebGLCubeRenderTarget!==!0&&($.map.width!==r.x||$.map.height!==r.y)&&$.map.setSize(r.x,r.y);const K=$.map.isWebGLCubeRenderTarget?6:$.getViewportCount();ie.isPointLight!==!0&&$.updateMatrices(ie,A);const se=($.camera.layers.mask&4294967294)!==0?$.camera.layers:A.layers;for(let de=0;de<K;de++){const he=$.getCamera(de);if(ie.isPointLight){const ae=$.camera,_e=$.matrix,xe=ie.distance||ae.far;xe!==ae.far&&(ae.far=xe,ae.updateProjectionMatrix()),Jo.setFromMatrixPosition(ie.matrixWorld),ae.position.copy(Jo),uh.copy(ae.position),uh.add(CT[de]),ae.up.copy(PT[de]),ae.lookAt(uh),ae.updateMatrixWorld(),_e.makeTranslation(-Jo.x,-Jo.y,-Jo.z),Ng.multiplyMatrices(ae.projectionMatrix,ae.matrixWorldInverse),$._frustum.setFromProjectionMatrix(Ng,ae.coordinateSystem,ae.reversedDepth)}if($.map.isWebGLCubeRenderTarget)i.setRenderTarget($.map,de),i.clear();else{de===0&&(i.setRenderTarget($.map),i.clear());const ae=$.getViewport(de);o.set(s.x*ae.x,s.y*ae.y,s.x*ae.z,s.y*ae.w),W.viewport(o)}n=$.getFrustum(de),b(v,A,he,ie,se,this.type)}$.isPointLightShadow!==!0&&this.type===oa&&M($,A),$.needsUpdate=!1}_=this.type,g.needsUpdate=!1,i.setRenderTarget(B,D,O)};function M(R,v){const A=e.update(E);f.defines.VSM_SAMPLES!==R.blurSamples&&(f.defines.VSM_SAMPLES=R.blurSamples,p.defines.VSM_SAMPLES=R.blurSamples,f.needsUpdate=!0,p.needsUpdate=!0),R.mapPass===null?R.mapPass=new ar(r.x,r.y,{format:ws,type:ur}):(R.mapPass.width!==R.map.width||R.mapPass.height!==R.map.height)&&R.mapPass.setSize(R.map.width,R.map.height),f.uniforms.shadow_pass.value=R.map.depthTexture,f.uniforms.resolution.value.set(R.map.width,R.map.height),f.uniforms.radius.value=R.radius,i.setRenderTarget(R.mapPass),i.clear(),i.renderBufferDirect(v,null,A,f,E,null),p.uniforms.shadow_pass.value=R.mapPass.texture,p.uniforms.resolution.value.set(R.map.width,R.map.height),p.uniforms.radius.value=R.radius,i.setRenderTarget(R.map),i.clear(),i.renderBufferDirect(v,null,A,p,E,null)}function S(R,v,A,B){let D=null;const O=A.isPointLight===!0?R.customDistanceMaterial:R.customDepthMaterial;if(O!==void 0)D=O;else if(D=A.isPointLight===!0?c:a,i.localClippingEnabled&&v.clipShadows===!0&&Array.isArray(v.clippingPlanes)&&v.clippingPlanes.length!==0||v.displacementMap&&v.displacementScale!==0||v.alphaMap&&v.alphaTest>0||v.map&&v.alphaTest>0||v.alphaToCoverage===!0){const W=D.uuid,j=v.uuid;let F=l[W];F===void 0&&(F={},l[W]=F);let Y=F[j];Y===void 0&&(Y=D.clone(),F[j]=Y,v.addEventListener("dispose",C)),D=Y}if(D.visible=v.visible,D.wireframe=v.wireframe,B===oa?D.side=v.shadowSide!==null?v.shadowSide:v.side:D.side=v.shadowSide!==null?v.shadowSide:d[v.side],D.alphaMap=v.alphaMap,D.alphaTest=v.alphaToCoverage===!0?.5:v.alphaTest,D.map=v.map,D.clipShadows=v.clipShadows,D.clippingPlanes=v.clippingPlanes,D.clipIntersection=v.clipIntersection,D.displacementMap=v.displacementMap,D.displacementScale=v.displacementScale,D.displacementBias=v.displacementBias,D.wireframeLinewidth=v.wireframeLinewidth,D.linewidth=v.linewidth,A.isPointLight===!0&&D.isMeshDistanceMaterial===!0){const W=i.properties.get(D);W.light=A}return D}function b(R,v,A,B,D,O){if(R.visible===!1)return;if(R.layers.test(D)&&(R.isMesh||R.isLine||R.isPoints)&&(R.castShadow||R.receiveShadow&&O===oa)&&(!R.frustumCulled||R.intersectsFrustum(n))){R.modelViewMatrix.multiplyMatrices(A.matrixWorldInverse,R.matrixWorld);const F=e.update(R),Y=R.material;if(Array.isArray(Y)){const ie=F.groups;for(let $=0,re=ie.length;$<re;$++){const ne=ie[$],K=Y[ne.materialIndex];if(K&&K.visible){const se=S(R,K,B,O);R.onBeforeShadow(i,R,v,A,F,se,ne),i.renderBufferDirect(A,null,F,se,R,ne),R.onAfterShadow(i,R,v,A,F,se,ne)}}}else if(Y.visible){const ie=S(R,Y,B,O);R.onBeforeShadow(i,R,v,A,F,ie,null),i.renderBufferDirect(A,null,F,ie,R,null),R.onAfterShadow(i,R,v,A,F,ie,null)}}const j=R.children;for(let F=0,Y=j.length;F<Y;F++)b(j[F],v,A,B,D,O)}function C(R){R.target.removeEventListener("dispose",C);for(const A in l){const B=l[A],D=R.target.uuid;D in B&&(B[D].dispose(),delete B[D])}}}function DT(i,e){function t(){let I=!1;const Q=new Wt;let te=null;const ye=new Wt(0,0,0,0);return{setMask:function(pe){te!==pe&&!I&&(i.colorMask(pe,pe,pe,pe),te=pe)},setLocked:function(pe){I=pe},setClear:function(pe,ve,Ee,Fe,Se){Se===!0&&(pe*=Fe,ve*=Fe,Ee*=Fe),Q.set(pe,ve,Ee,Fe),ye.equals(Q)===!1&&(i.clearColor(pe,ve,Ee,Fe),ye.copy(Q))},reset:function(){I=!1,te=null,ye.set(-1,0,0,0)}}}function n(){let I=!1,Q=!1,te=null,ye=null,pe=null;return{setReversed:function(ve){if(Q!==ve){const Ee=e.get("EXT_clip_control");ve?Ee.clipControlEXT(Ee.LOWER_LEFT_EXT,Ee.ZERO_TO_ONE_EXT):Ee.clipControlEXT(Ee.LOWER_LEFT_EXT,Ee.NEGATIVE_ONE_TO_ONE_EXT),Q=ve;const Fe=pe;pe=null,this.setClear(Fe)}},getReversed:function(){return Q},setTest:function(ve){ve?Me(i.DEPTH_TEST):ze(i.DEPTH_TEST)},setMask:function(ve){te!==ve&&!I&&(i.depthMask(ve),te=ve)},setFunc:function(ve){if(Q&&(ve=hM[ve]),ye!==ve){switch(ve){case kh:i.depthFunc(i.NEVER);break;case Bh:i.depthFunc(i.ALWAYS);break;case zh:i.depthFunc(i.LESS);break;case Ea:i.depthFunc(i.LEQUAL);break;case Hh:i.depthFunc(i.EQUAL);break;case Gh:i.depthFunc(i.GEQUAL);break;case Vh:i.depthFunc(i.GREATER);break;case Wh:i.depthFunc(i.NOTEQUAL);break;default:i.depthFunc(i.LEQUAL)}ye=ve}},setLocked:function(ve){I=ve},setClear:function(ve){pe!==ve&&(pe=ve,Q&&(ve=1-ve),i.clearDepth(ve))},reset:function(){I=!1,te=null,ye=null,pe=null,Q=!1}}}function r(){let I=!1,Q=null,te=null,ye=null,pe=null,ve=null,Ee=null,Fe=null,Se=null;return{setTest:function(We){I||(We?Me(i.STENCIL_TEST):ze(i.STENCIL_TEST))},setMask:function(We){Q!==We&&!I&&(i.stencilMask(We),Q=We)},setFunc:function(We,nt,Pe){(te!==We||ye!==nt||pe!==Pe)&&(i.stencilFunc(We,nt,Pe),te=We,ye=nt,pe=Pe)},setOp:function(We,nt,Pe){(ve!==We||Ee!==nt||Fe!==Pe)&&(i.stencilOp(We,nt,Pe),ve=We,Ee=nt,Fe=Pe)},setLocked:function(We){I=We},setClear:function(We){Se!==We&&(i.clearStencil(We),Se=We)},reset:function(){I=!1,Q=null,te=null,ye=null,pe=null,ve=null,Ee=null,Fe=null,Se=null}}}const s=new t,o=new n,a=new r;let c={};const l=new WeakMap;let h={},d={},f={},p=new WeakMap,m=[],E=null,g=!1,_=null,M=null,S=null,b=null,C=null,R=null,v=null,A=new ft(0,0,0),B=0,D=!1,O=null,W=null,j=null,F=null,Y=null;const ie=i.getParameter(i.MAX_COMBINED_TEXTURE_IMAGE_UNITS);let $=!1,re=0;const ne=i.getParameter(i.VERSION);ne.indexOf("WebGL")!==-1?(re=parseFloat(/^WebGL (\d)/.exec(ne)[1]),$=re>=1):ne.indexOf("OpenGL ES")!==-1&&(re=parseFloat(/^OpenGL ES (\d)/.exec(ne)[1]),$=re>=2);let K=null,se={};const de=i.getParameter(i.SCISSOR_BOX),he=i.getParameter(i.VIEWPORT),ae=new Wt().fromArray(de),_e=new Wt().fromArray(he);function xe(I,Q,te,ye){const pe=new Uint8Array(4),ve=i.createTexture();i.bindTexture(I,ve),i.texParameteri(I,i.TEXTURE_MIN_FILTER,i.NEAREST),i.texParameteri(I,i.TEXTURE_MAG_FILTER,i.NEAREST);for(let Ee=0;Ee<te;Ee++)I===i.TEXTURE_3D||I===i.TEXTURE_2D_ARRAY?i.texImage3D(Q,0,i.RGBA,1,1,ye,0,i.RGBA,i.UNSIGNED_BYTE,pe):i.texImage2D(Q+Ee,0,i.RGBA,1,1,0,i.RGBA,i.UNSIGNED_BYTE,pe);return ve}const me={};me[i.TEXTURE_2D]=xe(i.TEXTURE_2D,i.TEXTURE_2D,1),me[i.TEXTURE_CUBE_MAP]=xe(i.TEXTURE_CUBE_MAP,i.TEXTURE_CUBE_MAP_POSITIVE_X,6),me[i.TEXTURE_2D_ARRAY]=xe(i.TEXTURE_2D_ARRAY,i.TEXTURE_2D_ARRAY,1,1),me[i.TEXTURE_3D]=xe(i.TEXTURE_3D,i.TEXTURE_3D,1,1),s.setClear(0,0,0,1),o.setClear(1),a.setClear(0),Me(i.DEPTH_TEST),o.setFunc(Ea),It(!1),bt(pm),Me(i.CULL_FACE),Tt(go);function Me(I){h[I]!==!0&&(i.enable(I),h[I]=!0)}function ze(I){h[I]!==!1&&(i.disable(I),h[I]=!1)}function tt(I,Q){return f[I]!==Q?(i.bindFramebuffer(I,Q),f[I]=Q,I===i.DRAW_FRAMEBUFFER&&(f[i.FRAMEBUFFER]=Q),I===i.FRAMEBUFFER&&(f[i.DRAW_FRAMEBUFFER]=Q),!0):!1}function ke(I,Q){let te=m,ye=!1;if(I){te=p.get(Q),te===void 0&&(te=[],p.set(Q,te));const pe=I.textures;if(te.length!==pe.length||te[0]!==i.COLOR_ATTACHMENT0){for(let ve=0,Ee=pe.length;ve<Ee;ve++)te[ve]=i.COLOR_ATTACHMENT0+ve;te.length=pe.length,ye=!0}}else te[0]!==i.BACK&&(te[0]=i.BACK,ye=!0);ye&&i.drawBuffers(te)}function rt(I){return E!==I?(i.useProgram(I),E=I,!0):!1}const Ye={[lo]:i.FUNC_ADD,[NS]:i.FUNC_SUBTRACT,[US]:i.FUNC_REVERSE_SUBTRACT};Ye[OS]=i.MIN,Ye[FS]=i.MAX;const Je={[kS]:i.ZERO,[BS]:i.ONE,[zS]:i.SRC_COLOR,[x_]:i.SRC_ALPHA,[YS]:i.SRC_ALPHA_SATURATE,[WS]:i.DST_COLOR,[GS]:i.DST_ALPHA,[HS]:i.ONE_MINUS_SRC_COLOR,[y_]:i.ONE_MINUS_SRC_ALPHA,[XS]:i.ONE_MINUS_DST_COLOR,[VS]:i.ONE_MINUS_DST_ALPHA,[qS]:i.CONSTANT_COLOR,[$S]:i.ONE_MINUS_CONSTANT_COLOR,[ZS]:i.CONSTANT_ALPHA,[KS]:i.ONE_MINUS_CONSTANT_ALPHA};function Tt(I,Q,te,ye,pe,ve,Ee,Fe,Se,We){if(I===go){g===!0&&(ze(i.BLEND),g=!1);return}if(g===!1&&(Me(i.BLEND),g=!0),I!==IS){if(I!==_||We!==D){if((M!==lo||C!==lo)&&(i.blendEquation(i.FUNC_ADD),M=lo,C=lo),We)switch(I){case ma:i.blendFuncSeparate(i.ONE,i.ONE_MINUS_SRC_ALPHA,i.ONE,i.ONE_MINUS_SRC_ALPHA);break;case mm:i.blendFunc(i.ONE,i.ONE);break;case gm:i.blendFuncSeparate(i.ZERO,i.ONE_MINUS_SRC_COLOR,i.ZERO,i.ONE);break;case _m:i.blendFuncSeparate(i.DST_COLOR,i.ONE_MINUS_SRC_ALPHA,i.ZERO,i.ONE);break;default:wt("WebGLState: Invalid blending: ",I);break}else switch(I){case ma:i.blendFuncSeparate(i.SRC_ALPHA,i.ONE_MINUS_SRC_ALPHA,i.ONE,i.ONE_MINUS_SRC_ALPHA);break;case mm:i.blendFuncSeparate(i.SRC_ALPHA,i.ONE,i.ONE,i.ONE);break;case gm:wt("WebGLState: SubtractiveBlending requires material.premultipliedAlpha = true");break;case _m:wt("WebGLState: MultiplyBlending requires material.premultipliedAlpha = true");break;default:wt("WebGLState: Invalid blending: ",I);break}S=null,b=null,R=null,v=null,A.set(0,0,0),B=0,_=I,D=We}return}pe=pe||Q,ve=ve||te,Ee=Ee||ye,(Q!==M||pe!==C)&&(i.blendEquationSeparate(Ye[Q],Ye[pe]),M=Q,C=pe),(te!==S||ye!==b||ve!==R||Ee!==v)&&(i.blendFuncSeparate(Je[te],Je[ye],Je[ve],Je[Ee]),S=te,b=ye,R=ve,v=Ee),(Fe.equals(A)===!1||Se!==B)&&(i.blendColor(Fe.r,Fe.g,Fe.b,Se),A.copy(Fe),B=Se),_=I,D=!1}function Rt(I,Q){I.side===Ci?ze(i.CULL_FACE):Me(i.CULL_FACE);let te=I.side===ui;Q&&(te=!te),It(te),I.blending===ma&&I.transparent===!1?Tt(go):Tt(I.blending,I.blendEquation,I.blendSrc,I.blendDst,I.blendEquationAlpha,I.blendSrcAlpha,I.blendDstAlpha,I.blendColor,I.blendAlpha,I.premultipliedAlpha),o.setFunc(I.depthFunc),o.setTest(I.depthTest),o.setMask(I.depthWrite),s.setMask(I.colorWrite);const ye=I.stencilWrite;a.setTest(ye),ye&&(a.setMask(I.stencilWriteMask),a.setFunc(I.stencilFunc,I.stencilRef,I.stencilFuncMask),a.setOp(I.stencilFail,I.stencilZFail,I.stencilZPass)),ht(I.polygonOffset,I.polygonOffsetFactor,I.polygonOffsetUnits),I.alphaToCoverage===!0?Me(i.SAMPLE_ALPHA_TO_COVERAGE):ze(i.SAMPLE_ALPHA_TO_COVERAGE)}function It(I){O!==I&&(I?i.frontFace(i.CW):i.frontFace(i.CCW),O=I)}function bt(I){I!==PS?(Me(i.CULL_FACE),I!==W&&(I===pm?i.cullFace(i.BACK):I===LS?i.cullFace(i.FRONT):i.cullFace(i.FRONT_AND_BACK))):ze(i.CULL_FACE),W=I}function an(I){I!==j&&($&&i.lineWidth(I),j=I)}function ht(I,Q,te){I?(Me(i.POLYGON_OFFSET_FILL),(F!==Q||Y!==te)&&(F=Q,Y=te,o.getReversed()&&(Q=-Q,te=-te),i.polygonOffset(Q,te))):ze(i.POLYGON_OFFSET_FILL)}function Yt(I){I?Me(i.SCISSOR_TEST):ze(i.SCISSOR_TEST)}function Bt(I){I===void 0&&(I=i.TEXTURE0+ie-1),K!==I&&(i.activeTexture(I),K=I)}function qt(I,Q,te){te===void 0&&(K===null?te=i.TEXTURE0+ie-1:te=K);let ye=se[te];ye===void 0&&(ye={type:void 0,texture:void 0},se[te]=ye),(ye.type!==I||ye.texture!==Q)&&(K!==te&&(i.activeTexture(te),K=te),i.bindTexture(I,Q||me[I]),ye.type=I,ye.texture=Q)}function X(){const I=se[K];I!==void 0&&I.type!==void 0&&(i.bindTexture(I.type,null),I.type=void 0,I.texture=void 0)}function Te(){try{i.compressedTexImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function Ke(){try{i.compressedTexImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function je(){try{i.texSubImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function we(){try{i.texSubImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function Mt(){try{i.compressedTexSubImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function Oe(){try{i.compressedTexSubImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function $e(){try{i.texStorage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function u(){try{i.texStorage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function y(){try{i.texImage2D(...arguments)}catch(I){wt("WebGLState:",I)}}function x(){try{i.texImage3D(...arguments)}catch(I){wt("WebGLState:",I)}}function N(I){return d[I]!==void 0?d[I]:i.getParameter(I)}function U(I,Q){d[I]!==Q&&(i.pixelStorei(I,Q),d[I]=Q)}function z(I){ae.equals(I)===!1&&(i.scissor(I.x,I.y,I.z,I.w),ae.copy(I))}function Z(I){_e.equals(I)===!1&&(i.viewport(I.x,I.y,I.z,I.w),_e.copy(I))}function V(I,Q){let te=l.get(Q);te===void 0&&(te=new WeakMap,l.set(Q,te));let ye=te.get(I);ye===void 0&&(ye=i.getUniformBlockIndex(Q,I.name),i.uniformBlockBinding(Q,ye,ye),te.set(I,ye))}function q(I,Q,te){const pe=l.get(Q).get(I);c[pe]!==te&&(i.bindBufferBase(i.UNIFORM_BUFFER,pe,te),c[pe]=te)}function oe(){i.disable(i.BLEND),i.disable(i.CULL_FACE),i.disable(i.DEPTH_TEST),i.disable(i.POLYGON_OFFSET_FILL),i.disable(i.SCISSOR_TEST),i.disable(i.STENCIL_TEST),i.disable(i.SAMPLE_ALPHA_TO_COVERAGE),i.blendEquation(i.FUNC_ADD),i.blendFunc(i.ONE,i.ZERO),i.blendFuncSeparate(i.ONE,i.ZERO,i.ONE,i.ZERO),i.blendColor(0,0,0,0),i.colorMask(!0,!0,!0,!0),i.clearColor(0,0,0,0),i.depthMask(!0),i.depthFunc(i.LESS),o.setReversed(!1),i.clearDepth(1),i.stencilMask(4294967295),i.stencilFunc(i.ALWAYS,0,4294967295),i.stencilOp(i.KEEP,i.KEEP,i.KEEP),i.clearStencil(0),i.cullFace(i.BACK),i.frontFace(i.CCW),i.polygonOffset(0,0),i.activeTexture(i.TEXTURE0),i.bindFramebuffer(i.FRAMEBUFFER,null),i.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),i.bindFramebuffer(i.READ_FRAMEBUFFER,null),i.useProgram(null),i.lineWidth(1),i.scissor(0,0,i.canvas.width,i.canvas.height),i.viewport(0,0,i.canvas.width,i.canvas.height),i.pixelStorei(i.PACK_ALIGNMENT,4),i.pixelStorei(i.UNPACK_ALIGNMENT,4),i.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,!1),i.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,!1),i.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,i.BROWSER_DEFAULT_WEBGL),i.pixelStorei(i.PACK_ROW_LENGTH,0),i.pixelStorei(i.PACK_SKIP_PIXELS,0),i.pixelStorei(i.PACK_SKIP_ROWS,0),i.pixelStorei(i.UNPACK_ROW_LENGTH,0),i.pixelStorei(i.UNPACK_IMAGE_HEIGHT,0),i.pixelStorei(i.UNPACK_SKIP_PIXELS,0),i.pixelStorei(i.UNPACK_SKIP_ROWS,0),i.pixelStorei(i.UNPACK_SKIP_IMAGES,0),h={},d={},K=null,se={},f={},c={},p=new WeakMap,m=[],E=null,g=!1,_=null,M=null,S=null,b=null,C=null,R=null,v=null,A=new ft(0,0,0),B=0,D=!1,O=null,W=null,j=null,F=null,Y=null,ae.set(0,0,i.canvas.width,i.canvas.height),_e.set(0,0,i.canvas.width,i.canvas.height),s.reset(),o.reset(),a.reset()}return{buffers:{color:s,depth:o,stencil:a},enable:Me,disable:ze,bindFramebuffer:tt,drawBuffers:ke,useProgram:rt,setBlending:Tt,setMaterial:Rt,setFlipSided:It,setCullFace:bt,setLineWidth:an,setPolygonOffset:ht,setScissorTest:Yt,activeTexture:Bt,bindTexture:qt,unbindTexture:X,compressedTexImage2D:Te,compressedTexImage3D:Ke,texImage2D:y,texImage3D:x,pixelStorei:U,getParameter:N,updateUBOMapping:V,uniformBlockBinding:q,texStorage2D:$e,texStorage3D:u,texSubImage2D:je,texSubImage3D:we,compressedTexSubImage2D:Mt,compressedTexSubImage3D:Oe,scissor:z,viewport:Z,reset:oe}}function IT(i,e,t,n,r,s,o){const a=e.has("WEBGL_multisampled_render_to_texture")?e.get("WEBGL_multisampled_render_to_texture"):null,c=typeof navigator>"u"?!1:/OculusBrowser/g.test(navigator.userAgent),l=new Ue,h=new WeakMap,d=new Set;let f;const p=new WeakMap,m=new Set,E=new FinalizationRegistry(u=>m.delete(u));let g=!1;try{g=typeof OffscreenCanvas<"u"&&new OffscreenCanvas(1,1).getContext("2d")!==null}catch{}function _(u,y){return g?new OffscreenCanvas(u,y):gc("canvas")}function M(u,y,x){let N=1;const U=$e(u);if((U.width>x||U.height>x)&&(N=x/Math.max(U.width,U.height)),N<1)if(typeof HTMLImageElement<"u"&&u instanceof HTMLImageElement||typeof HTMLCanvasElement<"u"&&u instanceof HTMLCanvasElement||typeof ImageBitmap<"u"&&u instanceof ImageBitmap||typeof VideoFrame<"u"&&u instanceof VideoFrame){const z=Math.floor(N*U.width),Z=Math.floor(N*U.height);f===void 0&&(f=_(z,Z));const V=y?_(z,Z):f;return V.width=z,V.height=Z,V.getContext("2d").drawImage(u,0,0,z,Z),Qe("WebGLRenderer: Texture has been resized from ("+U.width+"x"+U.height+") to ("+z+"x"+Z+")."),V}else return"data"in u&&Qe("WebGLRenderer: Image in DataTexture is too big ("+U.width+"x"+U.height+")."),u;return u}function S(u){return u.generateMipmaps}function b(u){i.generateMipmap(u)}function C(u){return u.isWebGLCubeRenderTarget?i.TEXTURE_CUBE_MAP:u.isWebGL3DRenderTarget?i.TEXTURE_3D:u.isWebGLArrayRenderTarget||u.isCompressedArrayTexture?i.TEXTURE_2D_ARRAY:i.TEXTURE_2D}function R(u,y,x,N,U,z=!1){if(u!==null){if(i[u]!==void 0)return i[u];Qe("WebGLRenderer: Attempt to use non-existing WebGL internal format '"+u+"'")}let Z;N&&(Z=e.get("EXT_texture_norm16"),Z||Qe("WebGLRenderer: Unable to use normalized textures without EXT_texture_norm16 extension"));let V=y;if(y===i.RED&&(x===i.FLOAT&&(V=i.R32F),x===i.HALF_FLOAT&&(V=i.R16F),x===i.UNSIGNED_BYTE&&(V=i.R8),x===i.UNSIGNED_SHORT&&Z&&(V=Z.R16_EXT),x===i.SHORT&&Z&&(V=Z.R16_SNORM_EXT)),y===i.RED_INTEGER&&(x===i.UNSIGNED_BYTE&&(V=i.R8UI),x===i.UNSIGNED_SHORT&&(V=i.R16UI),x===i.UNSIGNED_INT&&(V=i.R32UI),x===i.BYTE&&(V=i.R8I),x===i.SHORT&&(V=i.R16I),x===i.INT&&(V=i.R32I)),y===i.RG&&(x===i.FLOAT&&(V=i.RG32F),x===i.HALF_FLOAT&&(V=i.RG16F),x===i.UNSIGNED_BYTE&&(V=i.RG8),x===i.UNSIGNED_SHORT&&Z&&(V=Z.RG16_EXT),x===i.SHORT&&Z&&(V=Z.RG16_SNORM_EXT)),y===i.RG_INTEGER&&(x===i.UNSIGNED_BYTE&&(V=i.RG8UI),x===i.UNSIGNED_SHORT&&(V=i.RG16UI),x===i.UNSIGNED_INT&&(V=i.RG32UI),x===i.BYTE&&(V=i.RG8I),x===i.SHORT&&(V=i.RG16I),x===i.INT&&(V=i.RG32I)),y===i.RGB_INTEGER&&(x===i.UNSIGNED_BYTE&&(V=i.RGB8UI),x===i.UNSIGNED_SHORT&&(V=i.RGB16UI),x===i.UNSIGNED_INT&&(V=i.RGB32UI),x===i.BYTE&&(V=i.RGB8I),x===i.SHORT&&(V=i.RGB16I),x===i.INT&&(V=i.RGB32I)),y===i.RGBA_INTEGER&&(x===i.UNSIGNED_BYTE&&(V=i.RGBA8UI),x===i.UNSIGNED_SHORT&&(V=i.RGBA16UI),x===i.UNSIGNED_INT&&(V=i.RGBA32UI),x===i.BYTE&&(V=i.RGBA8I),x===i.SHORT&&(V=i.RGBA16I),x===i.INT&&(V=i.RGBA32I)),y===i.RGB&&(x===i.UNSIGNED_SHORT&&Z&&(V=Z.RGB16_EXT),x===i.SHORT&&Z&&(V=Z.RGB16_SNORM_EXT),x===i.UNSIGNED_INT_5_9_9_9_REV&&(V=i.RGB9_E5),x===i.UNSIGNED_INT_10F_11F_11F_REV&&(V=i.R11F_G11F_B10F)),y===i.RGBA){const q=z?mc:yt.getTransfer(U);x===i.FLOAT&&(V=i.RGBA32F),x===i.HALF_FLOAT&&(V=i.RGBA16F),x===i.UNSIGNED_BYTE&&(V=q===Ft?i.SRGB8_ALPHA8:i.RGBA8),x===i.UNSIGNED_SHORT&&Z&&(V=Z.RGBA16_EXT),x===i.SHORT&&Z&&(V=Z.RGBA16_SNORM_EXT),x===i.UNSIGNED_SHORT_4_4_4_4&&(V=i.RGBA4),x===i.UNSIGNED_SHORT_5_5_5_1&&(V=i.RGB5_A1)}return(V===i.R16F||V===i.R32F||V===i.RG16F||V===i.RG32F||V===i.RGBA16F||V===i.RGBA32F)&&e.get("EXT_color_buffer_float"),V}function v(u,y){let x;return u?y===null||y===cr||y===Eo?x=i.DEPTH24_STENCIL8:y===Vi?x=i.DEPTH32F_STENCIL8:y===Aa&&(x=i.DEPTH24_STENCIL8,Qe("DepthTexture: 16 bit depth attachment is not supported with stencil. Using 24-bit attachment.")):y===null||y===cr||y===Eo?x=i.DEPTH_COMPONENT24:y===Vi?x=i.DEPTH_COMPONENT32F:y===Aa&&(x=i.DEPTH_COMPONENT16),x}function A(u,y){return S(u)===!0||u.isFramebufferTexture&&u.minFilter!==Vn&&u.minFilter!==ci?Math.log2(Math.max(y.width,y.height))+1:u.mipmaps.length>0?u.mipmaps.length:u.isCompressedTexture&&Array.isArray(u.image)?y.mipmaps.length:1}function B(u){const y=new WeakRef(u);n.get(u).__ref=y,m.add(y),E.register(u,y,y)}function D(u){const y=n.get(u).__ref;y!==void 0&&(m.delete(y),E.unregister(y))}function O(u){j(u.target)}function W(u){F(u.target)}function j(u){u.removeEventListener("dispose",O),D(u),ie(u),u.isVideoTexture&&h.delete(u),u.isHTMLTexture&&d.delete(u)}function F(u){u.removeEventListener("dispose",W),D(u),re(u)}function Y(){for(const u of m){const y=u.deref();y!==void 0&&(y.isRenderTarget===!0?F(y):j(y))}m.clear(),d.clear()}function ie(u){const y=n.get(u);if(y.__webglInit===void 0)return;const x=u.source,N=p.get(x);if(N){const U=N[y.__cacheKey];U.usedTimes--,U.usedTimes===0&&$(u),Object.keys(N).length===0&&p.delete(x)}n.remove(u)}function $(u){const y=n.get(u);i.deleteTexture(y.__webglTexture);const x=u.source,N=p.get(x);delete N[y.__cacheKey],o.memory.textures--}function re(u){const y=n.get(u);y.__depthDisposeCallback&&y.__depthDisposeCallback();const x=u.depthTexture;if(x&&x.renderTarget===u&&j(x),u.isWebGLCubeRenderTarget)for(let U=0;U<6;U++){if(Array.isArray(y.__webglFramebuffer[U]))for(let z=0;z<y.__webglFramebuffer[U].length;z++)i.deleteFramebuffer(y.__webglFramebuffer[U][z]);else i.deleteFramebuffer(y.__webglFramebuffer[U]);y.__webglDepthbuffer&&i.deleteRenderbuffer(y.__webglDepthbuffer[U])}else{if(Array.isArray(y.__webglFramebuffer))for(let U=0;U<y.__webglFramebuffer.length;U++)i.deleteFramebuffer(y.__webglFramebuffer[U]);else i.deleteFramebuffer(y.__webglFramebuffer);if(y.__webglDepthbuffer&&i.deleteRenderbuffer(y.__webglDepthbuffer),y.__webglMultisampledFramebuffer&&i.deleteFramebuffer(y.__webglMultisampledFramebuffer),y.__webglColorRenderbuffer)for(let U=0;U<y.__webglColorRenderbuffer.length;U++)y.__webglColorRenderbuffer[U]&&i.deleteRenderbuffer(y.__webglColorRenderbuffer[U]);y.__webglDepthRenderbuffer&&i.deleteRenderbuffer(y.__webglDepthRenderbuffer)}const N=u.textures;for(let U=0,z=N.length;U<z;U++){const Z=n.get(N[U]);Z.__webglTexture&&(i.deleteTexture(Z.__webglTexture),o.memory.textures--),n.remove(N[U])}n.remove(u)}let ne=0;function K(){ne=0}function se(){return ne}function de(u){ne=u}function he(){const u=ne;return u>=r.maxTextures&&Qe("WebGLTextures: Trying to use "+(u+1)+" texture units while this GPU supports only "+r.maxTextures),ne+=1,u}function ae(u){const y=[];return y.push(u.wrapS),y.push(u.wrapT),y.push(u.wrapR||0),y.push(u.magFilter),y.push(u.minFilter),y.push(u.anisotropy),y.push(u.internalFormat),y.push(u.format),y.push(u.type),y.push(u.generateMipmaps),y.push(u.mipmapsAutoUpdate),y.push(u.premultiplyAlpha),y.push(u.flipY),y.push(u.unpackAlignment),y.push(u.colorSpace),y.join()}function _e(u,y){const x=n.get(u);if(u.isVideoTexture&&Mt(u),u.isRenderTargetTexture===!1&&u.isExternalTexture!==!0&&u.version>0&&x.__version!==u.version){const N=u.image;if(N===null)Qe("WebGLRenderer: Texture marked for update but no image data found.");else if(N.complete===!1)Qe("WebGLRenderer: Texture marked for update but image is incomplete");else{Rt(x,u,y);return}}else u.isExternalTexture&&(x.__webglTexture=u.sourceTexture?u.sourceTexture:null);t.bindTexture(i.TEXTURE_2D,x.__webglTexture,i.TEXTURE0+y)}function xe(u,y){const x=n.get(u);if(u.isRenderTargetTexture===!1&&u.version>0&&x.__version!==u.version){Rt(x,u,y);return}else u.isExternalTexture&&(x.__webglTexture=u.sourceTexture?u.sourceTexture:null);t.bindTexture(i.TEXTURE_2D_ARRAY,x.__webglTexture,i.TEXTURE0+y)}function me(u,y){const x=n.get(u);if(u.isRenderTargetTexture===!1&&u.version>0&&x.__version!==u.version){Rt(x,u,y);return}t.bindTexture(i.TEXTURE_3D,x.__webglTexture,i.TEXTURE0+y)}function Me(u,y){const x=n.get(u);if(u.version>0&&x.__version!==u.version){It(x,u,y);return}t.bindTexture(i.TEXTURE_CUBE_MAP,x.__webglTexture,i.TEXTURE0+y)}const ze={[Xh]:i.REPEAT,[wr]:i.CLAMP_TO_EDGE,[Yh]:i.MIRRORED_REPEAT},tt={[Vn]:i.NEAREST,[QS]:i.NEAREST_MIPMAP_NEAREST,[Qa]:i.NEAREST_MIPMAP_LINEAR,[ci]:i.LINEAR,[Iu]:i.LINEAR_MIPMAP_NEAREST,[Jr]:i.LINEAR_MIPMAP_LINEAR},ke={[iM]:i.NEVER,[F_]:i.ALWAYS,[rM]:i.LESS,[U_]:i.LEQUAL,[sM]:i.EQUAL,[O_]:i.GEQUAL,[oM]:i.GREATER,[aM]:i.NOTEQUAL};function rt(u,y){if(y.type===Vi&&e.has("OES_texture_float_linear")===!1&&(y.magFilter===ci||y.magFilter===Iu||y.magFilter===Qa||y.magFilter===Jr||y.minFilter===ci||y.minFilter===Iu||y.minFilter===Qa||y.minFilter===Jr)&&Qe("WebGLRenderer: Unable to use linear filtering with floating point textures. OES_texture_float_linear not supported on this device."),i.texParameteri(u,i.TEXTURE_WRAP_S,ze[y.wrapS]),i.texParameteri(u,i.TEXTURE_WRAP_T,ze[y.wrapT]),(u===i.TEXTURE_3D||u===i.TEXTURE_2D_ARRAY)&&i.texParameteri(u,i.TEXTURE_WRAP_R,ze[y.wrapR]),i.texParameteri(u,i.TEXTURE_MAG_FILTER,tt[y.magFilter]),i.texParameteri(u,i.TEXTURE_MIN_FILTER,tt[y.minFilter]),y.compareFunction&&(i.texParameteri(u,i.TEXTURE_COMPARE_MODE,i.COMPARE_REF_TO_TEXTURE),i.texParameteri(u,i.TEXTURE_COMPARE_FUNC,ke[y.compareFunction])),e.has("EXT_texture_filter_anisotropic")===!0){if(y.magFilter===Vn||y.minFilter!==Qa&&y.minFilter!==Jr||y.type===Vi&&e.has("OES_texture_float_linear")===!1)return;if(y.anisotropy>1||n.get(y).__currentAnisotropy){const x=e.get("EXT_texture_filter_anisotropic");i.texParameterf(u,x.TEXTURE_MAX_ANISOTROPY_EXT,Math.min(y.anisotropy,r.getMaxAnisotropy())),n.get(y).__currentAnisotropy=y.anisotropy}}}function Ye(u,y){let x=!1;u.__webglInit===void 0&&(u.__webglInit=!0,y.addEventListener("dispose",O),B(y));const N=y.source;let U=p.get(N);U===void 0&&(U={},p.set(N,U));const z=ae(y);if(z!==u.__cacheKey){U[z]===void 0&&(U[z]={texture:i.createTexture(),usedTimes:0},o.memory.textures++,x=!0),U[z].usedTimes++;const Z=U[u.__cacheKey];Z!==void 0&&(U[u.__cacheKey].usedTimes--,Z.usedTimes===0&&$(y)),u.__cacheKey=z,u.__webglTexture=U[z].texture}return x}function Je(u,y,x){return Math.floor(Math.floor(u/x)/y)}function Tt(u,y,x,N){const z=u.updateRanges;if(z.length===0)t.texSubImage2D(i.TEXTURE_2D,0,0,0,y.width,y.height,x,N,y.data);else{z.sort((I,Q)=>I.start-Q.start);let Z=0;for(let I=1;I<z.length;I++){const Q=z[Z],te=z[I],ye=Q.start+Q.count,pe=Je(te.start,y.width,4),ve=Je(Q.start,y.width,4);te.start<=ye+1&&pe===ve&&Je(te.start+te.count-1,y.width,4)===pe?Q.count=Math.max(Q.count,te.start+te.count-Q.start):(++Z,z[Z]=te)}z.length=Z+1;const V=t.getParameter(i.UNPACK_ROW_LENGTH),q=t.getParameter(i.UNPACK_SKIP_PIXELS),oe=t.getParameter(i.UNPACK_SKIP_ROWS);t.pixelStorei(i.UNPACK_ROW_LENGTH,y.width);for(let I=0,Q=z.length;I<Q;I++){const te=z[I],ye=Math.floor(te.start/4),pe=Math.ceil(te.count/4),ve=ye%y.width,Ee=Math.floor(ye/y.width),Fe=pe,Se=1;t.pixelStorei(i.UNPACK_SKIP_PIXELS,ve),t.pixelStorei(i.UNPACK_SKIP_ROWS,Ee),t.texSubImage2D(i.TEXTURE_2D,0,ve,Ee,Fe,Se,x,N,y.data)}u.clearUpdateRanges(),t.pixelStorei(i.UNPACK_ROW_LENGTH,V),t.pixelStorei(i.UNPACK_SKIP_PIXELS,q),t.pixelStorei(i.UNPACK_SKIP_ROWS,oe)}}function Rt(u,y,x){let N=i.TEXTURE_2D;(y.isDataArrayTexture||y.isCompressedArrayTexture)&&(N=i.TEXTURE_2D_ARRAY),y.isData3DTexture&&(N=i.TEXTURE_3D);const U=Ye(u,y),z=y.source;t.bindTexture(N,u.__webglTexture,i.TEXTURE0+x);const Z=n.get(z);if(z.version!==Z.__version||U===!0){if(t.activeTexture(i.TEXTURE0+x),(typeof ImageBitmap<"u"&&y.image instanceof ImageBitmap)===!1){const Se=yt.getPrimaries(yt.workingColorSpace),We=y.colorSpace===Kr?null:yt.getPrimaries(y.colorSpace),nt=y.colorSpace===Kr||Se===We?i.NONE:i.BROWSER_DEFAULT_WEBGL;t.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,y.flipY),t.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,y.premultiplyAlpha),t.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,nt)}t.pixelStorei(i.UNPACK_ALIGNMENT,y.unpackAlignment);let q=M(y.image,!1,r.maxTextureSize);q=Oe(y,q);const oe=s.convert(y.format,y.colorSpace),I=s.convert(y.type);let Q=R(y.internalFormat,oe,I,y.normalized,y.colorSpace,y.isVideoTexture);rt(N,y);let te;const ye=y.mipmaps,pe=y.isVideoTexture!==!0,ve=Z.__version===void 0||U===!0,Ee=z.dataReady,Fe=A(y,q);if(y.isDepthTexture)Q=v(y.format===jr,y.type),ve&&(pe?t.texStorage2D(i.TEXTURE_2D,1,Q,q.width,q.height):t.texImage2D(i.TEXTURE_2D,0,Q,q.width,q.height,0,oe,I,null));else if(y.isDataTexture)if(ye.length>0){pe&&ve&&t.texStorage2D(i.TEXTURE_2D,Fe,Q,ye[0].width,ye[0].height);for(let Se=0,We=ye.length;Se<We;Se++)te=ye[Se],pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,I,te.data):t.texImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,oe,I,te.data);y.generateMipmaps=!1}else pe?(ve&&t.texStorage2D(i.TEXTURE_2D,Fe,Q,q.width,q.height),Ee&&Tt(y,q,oe,I)):t.texImage2D(i.TEXTURE_2D,0,Q,q.width,q.height,0,oe,I,q.data);else if(y.isCompressedTexture)if(y.isCompressedArrayTexture){pe&&ve&&t.texStorage3D(i.TEXTURE_2D_ARRAY,Fe,Q,ye[0].width,ye[0].height,q.depth);for(let Se=0,We=ye.length;Se<We;Se++)if(te=ye[Se],y.format!==or)if(oe!==null)if(pe){if(Ee)if(y.layerUpdates.size>0){const nt=dg(te.width,te.height,y.format,y.type);for(const Pe of y.layerUpdates){const lt=te.data.subarray(Pe*nt/te.data.BYTES_PER_ELEMENT,(Pe+1)*nt/te.data.BYTES_PER_ELEMENT);t.compressedTexSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,Pe,te.width,te.height,1,oe,lt)}}else t.compressedTexSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,0,te.width,te.height,q.depth,oe,te.data)}else t.compressedTexImage3D(i.TEXTURE_2D_ARRAY,Se,Q,te.width,te.height,q.depth,0,te.data,0,0);else Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .uploadTexture()");else pe?Ee&&t.texSubImage3D(i.TEXTURE_2D_ARRAY,Se,0,0,0,te.width,te.height,q.depth,oe,I,te.data):t.texImage3D(i.TEXTURE_2D_ARRAY,Se,Q,te.width,te.height,q.depth,0,oe,I,te.data);y.layerUpdates.size>0&&y.clearLayerUpdates()}else{pe&&ve&&t.texStorage2D(i.TEXTURE_2D,Fe,Q,ye[0].width,ye[0].height);for(let Se=0,We=ye.length;Se<We;Se++)te=ye[Se],y.format!==or?oe!==null?pe?Ee&&t.compressedTexSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,te.data):t.compressedTexImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,te.data):Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .uploadTexture()"):pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,te.width,te.height,oe,I,te.data):t.texImage2D(i.TEXTURE_2D,Se,Q,te.width,te.height,0,oe,I,te.data)}else if(y.isDataArrayTexture)if(pe){if(ve&&t.texStorage3D(i.TEXTURE_2D_ARRAY,Fe,Q,q.width,q.height,q.depth),Ee)if(y.layerUpdates.size>0){const Se=dg(q.width,q.height,y.format,y.type);for(const We of y.layerUpdates){const nt=q.data.subarray(We*Se/q.data.BYTES_PER_ELEMENT,(We+1)*Se/q.data.BYTES_PER_ELEMENT);t.texSubImage3D(i.TEXTURE_2D_ARRAY,0,0,0,We,q.width,q.height,1,oe,I,nt)}y.clearLayerUpdates()}else t.texSubImage3D(i.TEXTURE_2D_ARRAY,0,0,0,0,q.width,q.height,q.depth,oe,I,q.data)}else t.texImage3D(i.TEXTURE_2D_ARRAY,0,Q,q.width,q.height,q.depth,0,oe,I,q.data);else if(y.isData3DTexture)pe?(ve&&t.texStorage3D(i.TEXTURE_3D,Fe,Q,q.width,q.height,q.depth),Ee&&t.texSubImage3D(i.TEXTURE_3D,0,0,0,0,q.width,q.height,q.depth,oe,I,q.data)):t.texImage3D(i.TEXTURE_3D,0,Q,q.width,q.height,q.depth,0,oe,I,q.data);else if(y.isFramebufferTexture){if(ve)if(pe)t.texStorage2D(i.TEXTURE_2D,Fe,Q,q.width,q.height);else{let Se=q.width,We=q.height;for(let nt=0;nt<Fe;nt++)t.texImage2D(i.TEXTURE_2D,nt,Q,Se,We,0,oe,I,null),Se>>=1,We>>=1}}else if(y.isHTMLTexture){if("texElementImage2D"in i){const Se=i.canvas;if(Se.hasAttribute("layoutsubtree")||Se.setAttribute("layoutsubtree","true"),q.parentNode!==Se){Se.appendChild(q),d.add(y),Se.onpaint=We=>{const nt=We.changedElements;for(const Pe of d)nt.includes(Pe.image)&&(Pe.needsUpdate=!0)},Se.requestPaint();return}if(i.texElementImage2D.length===3)i.texElementImage2D(i.TEXTURE_2D,i.RGBA8,q);else{const nt=i.RGBA,Pe=i.RGBA,lt=i.UNSIGNED_BYTE;i.texElementImage2D(i.TEXTURE_2D,0,nt,Pe,lt,q)}i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MIN_FILTER,i.LINEAR),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_WRAP_S,i.CLAMP_TO_EDGE),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_WRAP_T,i.CLAMP_TO_EDGE)}}else if(ye.length>0){if(pe&&ve){const Se=$e(ye[0]);t.texStorage2D(i.TEXTURE_2D,Fe,Q,Se.width,Se.height)}for(let Se=0,We=ye.length;Se<We;Se++)te=ye[Se],pe?Ee&&t.texSubImage2D(i.TEXTURE_2D,Se,0,0,oe,I,te):t.texImage2D(i.TEXTURE_2D,Se,Q,oe,I,te);y.generateMipmaps=!1}else if(pe){if(ve){const Se=$e(q);t.texStorage2D(i.TEXTURE_2D,Fe,Q,Se.width,Se.height)}Ee&&t.texSubImage2D(i.TEXTURE_2D,0,0,0,oe,I,q)}else t.texImage2D(i.TEXTURE_2D,0,Q,oe,I,q);S(y)&&y.mipmapsAutoUpdate===!0&&b(N),Z.__version=z.version,y.onUpdate&&y.onUpdate(y)}u.__version=y.version}function It(u,y,x){if(y.image.length!==6)return;const N=Ye(u,y),U=y.source;t.bindTexture(i.TEXTURE_CUBE_MAP,u.__webglTexture,i.TEXTURE0+x);const z=n.get(U);if(U.version!==z.__version||N===!0){t.activeTexture(i.TEXTURE0+x);const Z=yt.getPrimaries(yt.workingColorSpace),V=y.colorSpace===Kr?null:yt.getPrimaries(y.colorSpace),q=y.colorSpace===Kr||Z===V?i.NONE:i.BROWSER_DEFAULT_WEBGL;t.pixelStorei(i.UNPACK_FLIP_Y_WEBGL,y.flipY),t.pixelStorei(i.UNPACK_PREMULTIPLY_ALPHA_WEBGL,y.premultiplyAlpha),t.pixelStorei(i.UNPACK_ALIGNMENT,y.unpackAlignment),t.pixelStorei(i.UNPACK_COLORSPACE_CONVERSION_WEBGL,q);const oe=y.isCompressedTexture||y.image[0].isCompressedTexture,I=y.image[0]&&y.image[0].isDataTexture,Q=[];for(let Pe=0;Pe<6;Pe++)!oe&&!I?Q[Pe]=M(y.image[Pe],!0,r.maxCubemapSize):Q[Pe]=I?y.image[Pe].image:y.image[Pe],Q[Pe]=Oe(y,Q[Pe]);const te=Q[0],ye=s.convert(y.format,y.colorSpace),pe=s.convert(y.type);let ve=R(y.internalFormat,ye,pe,y.normalized,y.colorSpace);const Ee=y.isVideoTexture!==!0,Fe=z.__version===void 0||N===!0,Se=U.dataReady;let We=A(y,te);rt(i.TEXTURE_CUBE_MAP,y);let nt;if(y.isDepthTexture){if(ve=v(y.format===jr,y.type),Fe)if(Ee)t.texStorage2D(i.TEXTURE_CUBE_MAP,1,ve,te.width,te.height);else for(let Pe=0;Pe<6;Pe++)t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,te.width,te.height,0,ye,pe,null)}else if(oe){Ee&&Fe&&t.texStorage2D(i.TEXTURE_CUBE_MAP,We,ve,te.width,te.height);for(let Pe=0;Pe<6;Pe++){nt=Q[Pe].mipmaps;for(let lt=0;lt<nt.length;lt++){const $t=nt[lt];y.format!==or?ye!==null?Ee?Se&&t.compressedTexSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,0,0,$t.width,$t.height,ye,$t.data):t.compressedTexImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,ve,$t.width,$t.height,0,$t.data):Qe("WebGLRenderer: Attempt to load unsupported compressed texture format in .setTextureCube()"):Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,0,0,$t.width,$t.height,ye,pe,$t.data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt,ve,$t.width,$t.height,0,ye,pe,$t.data)}}}else{if(nt=y.mipmaps,Ee&&Fe){nt.length>0&&We++;const Pe=$e(Q[0]);t.texStorage2D(i.TEXTURE_CUBE_MAP,We,ve,Pe.width,Pe.height)}for(let Pe=0;Pe<6;Pe++)if(I){Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,0,0,Q[Pe].width,Q[Pe].height,ye,pe,Q[Pe].data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,Q[Pe].width,Q[Pe].height,0,ye,pe,Q[Pe].data);for(let lt=0;lt<nt.length;lt++){const Zn=nt[lt].image[Pe].image;Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,0,0,Zn.width,Zn.height,ye,pe,Zn.data):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,ve,Zn.width,Zn.height,0,ye,pe,Zn.data)}}else{Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,0,0,ye,pe,Q[Pe]):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,0,ve,ye,pe,Q[Pe]);for(let lt=0;lt<nt.length;lt++){const $t=nt[lt];Ee?Se&&t.texSubImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,0,0,ye,pe,$t.image[Pe]):t.texImage2D(i.TEXTURE_CUBE_MAP_POSITIVE_X+Pe,lt+1,ve,ye,pe,$t.image[Pe])}}}S(y)&&y.mipmapsAutoUpdate===!0&&b(i.TEXTURE_CUBE_MAP),z.__version=U.version,y.onUpdate&&y.onUpdate(y)}u.__version=y.version}function bt(u,y,x,N,U,z){const Z=s.convert(x.format,x.colorSpace),V=s.convert(x.type),q=R(x.internalFormat,Z,V,x.normalized,x.colorSpace),oe=n.get(y),I=n.get(x);if(I.__renderTarget=y,!oe.__hasExternalTextures){const Q=Math.max(1,y.width>>z),te=Math.max(1,y.height>>z);U===i.TEXTURE_3D||U===i.TEXTURE_2D_ARRAY?t.texImage3D(U,z,q,Q,te,y.depth,0,Z,V,null):t.texImage2D(U,z,q,Q,te,0,Z,V,null)}t.bindFramebuffer(i.FRAMEBUFFER,u),we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,N,U,I.__webglTexture,0,je(y)):(U===i.TEXTURE_2D||U>=i.TEXTURE_CUBE_MAP_POSITIVE_X&&U<=i.TEXTURE_CUBE_MAP_NEGATIVE_Z)&&i.framebufferTexture2D(i.FRAMEBUFFER,N,U,I.__webglTexture,z),t.bindFramebuffer(i.FRAMEBUFFER,null)}function an(u,y,x){if(i.bindRenderbuffer(i.RENDERBUFFER,u),y.depthBuffer){const N=y.depthTexture,U=N&&N.isDepthTexture?N.type:null,z=v(y.stencilBuffer,U),Z=y.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;we(y)?a.renderbufferStorageMultisampleEXT(i.RENDERBUFFER,je(y),z,y.width,y.height):x?i.renderbufferStorageMultisample(i.RENDERBUFFER,je(y),z,y.width,y.height):i.renderbufferStorage(i.RENDERBUFFER,z,y.width,y.height),i.framebufferRenderbuffer(i.FRAMEBUFFER,Z,i.RENDERBUFFER,u)}else{const N=y.textures;for(let U=0;U<N.length;U++){const z=N[U],Z=s.convert(z.format,z.colorSpace),V=s.convert(z.type),q=R(z.internalFormat,Z,V,z.normalized,z.colorSpace);we(y)?a.renderbufferStorageMultisampleEXT(i.RENDERBUFFER,je(y),q,y.width,y.height):x?i.renderbufferStorageMultisample(i.RENDERBUFFER,je(y),q,y.width,y.height):i.renderbufferStorage(i.RENDERBUFFER,q,y.width,y.height)}}i.bindRenderbuffer(i.RENDERBUFFER,null)}function ht(u,y,x){const N=y.isWebGLCubeRenderTarget===!0;if(t.bindFramebuffer(i.FRAMEBUFFER,u),!(y.depthTexture&&y.depthTexture.isDepthTexture))throw new Error("THREE.WebGLTextures: renderTarget.depthTexture must be an instance of THREE.DepthTexture.");const U=n.get(y.depthTexture);U.__renderTarget=y;const z=N?y.depthTexture.image[0]:y.depthTexture.image;(!U.__webglTexture||z.width!==y.width||z.height!==y.height)&&(z.width=y.width,z.height=y.height,y.depthTexture.needsUpdate=!0),N?Me(y.depthTexture,0):_e(y.depthTexture,0);const Z=U.__webglTexture,V=je(y),q=N?i.TEXTURE_CUBE_MAP_POSITIVE_X+x:i.TEXTURE_2D,oe=y.depthTexture.format===jr?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;if(y.depthTexture.format===ns)we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,oe,q,Z,0,V):i.framebufferTexture2D(i.FRAMEBUFFER,oe,q,Z,0);else if(y.depthTexture.format===jr)we(y)?a.framebufferTexture2DMultisampleEXT(i.FRAMEBUFFER,oe,q,Z,0,V):i.framebufferTexture2D(i.FRAMEBUFFER,oe,q,Z,0);else throw new Error("THREE.WebGLTextures: Unknown depthTexture format.")}function Yt(u){const y=n.get(u),x=u.isWebGLCubeRenderTarget===!0;if(y.__boundDepthTexture!==u.depthTexture){const N=u.depthTexture;if(y.__depthDisposeCallback&&y.__depthDisposeCallback(),N){const U=()=>{delete y.__boundDepthTexture,delete y.__depthDisposeCallback,N.removeEventListener("dispose",U)};N.addEventListener("dispose",U),y.__depthDisposeCallback=U}y.__boundDepthTexture=N}if(u.depthTexture&&!y.__autoAllocateDepthBuffer)if(x)for(let N=0;N<6;N++)ht(y.__webglFramebuffer[N],u,N);else u.texture.mipmaps.length>0?ht(y.__webglFramebuffer[0],u,0):ht(y.__webglFramebuffer,u,0);else if(x){y.__webglDepthbuffer=[];for(let N=0;N<6;N++)if(t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer[N]),y.__webglDepthbuffer[N]===void 0)y.__webglDepthbuffer[N]=i.createRenderbuffer(),an(y.__webglDepthbuffer[N],u,!1);else{const U=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,z=y.__webglDepthbuffer[N];i.bindRenderbuffer(i.RENDERBUFFER,z),i.framebufferRenderbuffer(i.FRAMEBUFFER,U,i.RENDERBUFFER,z)}}else if(u.texture.mipmaps.length>0?t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer[0]):t.bindFramebuffer(i.FRAMEBUFFER,y.__webglFramebuffer),y.__webglDepthbuffer===void 0)y.__webglDepthbuffer=i.createRenderbuffer(),an(y.__webglDepthbuffer,u,!1);else{const U=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,z=y.__webglDepthbuffer;i.bindRenderbuffer(i.RENDERBUFFER,z),i.framebufferRenderbuffer(i.FRAMEBUFFER,U,i.RENDERBUFFER,z)}t.bindFramebuffer(i.FRAMEBUFFER,null)}function Bt(u,y,x){const N=n.get(u);y!==void 0&&bt(N.__webglFramebuffer,u,u.texture,i.COLOR_ATTACHMENT0,i.TEXTURE_2D,0),x!==void 0&&Yt(u)}function qt(u){const y=u.texture,x=n.get(u),N=n.get(y);u.addEventListener("dispose",W),B(u);const U=u.textures,z=u.isWebGLCubeRenderTarget===!0,Z=U.length>1;if(Z||(N.__webglTexture===void 0&&(N.__webglTexture=i.createTexture()),N.__version=y.version,o.memory.textures++),z){x.__webglFramebuffer=[];for(let V=0;V<6;V++)if(y.mipmaps.length>0){x.__webglFramebuffer[V]=[];for(let q=0;q<y.mipmaps.length;q++)x.__webglFramebuffer[V][q]=i.createFramebuffer()}else x.__webglFramebuffer[V]=i.createFramebuffer()}else{if(y.mipmaps.length>0){x.__webglFramebuffer=[];for(let V=0;V<y.mipmaps.length;V++)x.__webglFramebuffer[V]=i.createFramebuffer()}else x.__webglFramebuffer=i.createFramebuffer();if(Z)for(let V=0,q=U.length;V<q;V++){const oe=n.get(U[V]);oe.__webglTexture===void 0&&(oe.__webglTexture=i.createTexture(),o.memory.textures++)}if(u.samples>0&&we(u)===!1){x.__webglMultisampledFramebuffer=i.createFramebuffer(),x.__webglColorRenderbuffer=[],t.bindFramebuffer(i.FRAMEBUFFER,x.__webglMultisampledFramebuffer);for(let V=0;V<U.length;V++){const q=U[V];x.__webglColorRenderbuffer[V]=i.createRenderbuffer(),i.bindRenderbuffer(i.RENDERBUFFER,x.__webglColorRenderbuffer[V]);const oe=s.convert(q.format,q.colorSpace),I=s.convert(q.type),Q=R(q.internalFormat,oe,I,q.normalized,q.colorSpace,u.isXRRenderTarget===!0),te=je(u);i.renderbufferStorageMultisample(i.RENDERBUFFER,te,Q,u.width,u.height),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+V,i.RENDERBUFFER,x.__webglColorRenderbuffer[V])}i.bindRenderbuffer(i.RENDERBUFFER,null),u.depthBuffer&&(x.__webglDepthRenderbuffer=i.createRenderbuffer(),an(x.__webglDepthRenderbuffer,u,!0)),t.bindFramebuffer(i.FRAMEBUFFER,null)}}if(z){t.bindTexture(i.TEXTURE_CUBE_MAP,N.__webglTexture),rt(i.TEXTURE_CUBE_MAP,y);for(let V=0;V<6;V++)if(y.mipmaps.length>0)for(let q=0;q<y.mipmaps.length;q++)bt(x.__webglFramebuffer[V][q],u,y,i.COLOR_ATTACHMENT0,i.TEXTURE_CUBE_MAP_POSITIVE_X+V,q);else bt(x.__webglFramebuffer[V],u,y,i.COLOR_ATTACHMENT0,i.TEXTURE_CUBE_MAP_POSITIVE_X+V,0);S(y)?b(i.TEXTURE_CUBE_MAP):y.mipmaps.length>0&&i.texParameteri(i.TEXTURE_CUBE_MAP,i.TEXTURE_MAX_LEVEL,y.mipmaps.length-1),t.unbindTexture()}else if(Z){for(let V=0,q=U.length;V<q;V++){const oe=U[V],I=n.get(oe);let Q=i.TEXTURE_2D;(u.isWebGL3DRenderTarget||u.isWebGLArrayRenderTarget)&&(Q=u.isWebGL3DRenderTarget?i.TEXTURE_3D:i.TEXTURE_2D_ARRAY),t.bindTexture(Q,I.__webglTexture),rt(Q,oe),bt(x.__webglFramebuffer,u,oe,i.COLOR_ATTACHMENT0+V,Q,0),S(oe)&&b(Q)}t.unbindTexture()}else{let V=i.TEXTURE_2D;if((u.isWebGL3DRenderTarget||u.isWebGLArrayRenderTarget)&&(V=u.isWebGL3DRenderTarget?i.TEXTURE_3D:i.TEXTURE_2D_ARRAY),t.bindTexture(V,N.__webglTexture),rt(V,y),y.mipmaps.length>0)for(let q=0;q<y.mipmaps.length;q++)bt(x.__webglFramebuffer[q],u,y,i.COLOR_ATTACHMENT0,V,q);else bt(x.__webglFramebuffer,u,y,i.COLOR_ATTACHMENT0,V,0);S(y)?b(V):y.mipmaps.length>0&&i.texParameteri(V,i.TEXTURE_MAX_LEVEL,y.mipmaps.length-1),t.unbindTexture()}u.depthBuffer&&Yt(u)}function X(u){const y=u.textures;for(let x=0,N=y.length;x<N;x++){const U=y[x];if(S(U)&&U.mipmapsAutoUpdate===!0){const z=C(u),Z=n.get(U).__webglTexture;t.bindTexture(z,Z),b(z),t.unbindTexture()}}}const Te=[];function Ke(u){if(u.samples>0){if(we(u)===!1){const y=u.textures,x=u.width,N=u.height;let U=i.COLOR_BUFFER_BIT;const z=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT,Z=n.get(u),V=y.length>1;if(V)for(let oe=0;oe<y.length;oe++)t.bindFramebuffer(i.FRAMEBUFFER,Z.__webglMultisampledFramebuffer),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.RENDERBUFFER,null),t.bindFramebuffer(i.FRAMEBUFFER,Z.__webglFramebuffer),i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.TEXTURE_2D,null,0);t.bindFramebuffer(i.READ_FRAMEBUFFER,Z.__webglMultisampledFramebuffer),u.texture.mipmaps.length>0?t.bindFramebuffer(i.DRAW_FRAMEBUFFER,Z.__webglFramebuffer[0]):t.bindFramebuffer(i.DRAW_FRAMEBUFFER,Z.__webglFramebuffer);for(let oe=0;oe<y.length;oe++){if(u.resolveDepthBuffer&&(u.depthBuffer&&(U|=i.DEPTH_BUFFER_BIT),u.stencilBuffer&&u.resolveStencilBuffer&&(U|=i.STENCIL_BUFFER_BIT)),V){i.framebufferRenderbuffer(i.READ_FRAMEBUFFER,i.COLOR_ATTACHMENT0,i.RENDERBUFFER,Z.__webglColorRenderbuffer[oe]);const I=n.get(y[oe]).__webglTexture;i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0,i.TEXTURE_2D,I,0)}i.blitFramebuffer(0,0,x,N,0,0,x,N,U,i.NEAREST),c===!0&&(Te.length=0,Te.push(i.COLOR_ATTACHMENT0+oe),u.depthBuffer&&u.storeMultisampledDepthBuffer===!1&&Te.push(z),i.invalidateFramebuffer(i.READ_FRAMEBUFFER,Te))}if(t.bindFramebuffer(i.READ_FRAMEBUFFER,null),t.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),V)for(let oe=0;oe<y.length;oe++){t.bindFramebuffer(i.FRAMEBUFFER,Z.__webglMultisampledFramebuffer),i.framebufferRenderbuffer(i.FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.RENDERBUFFER,Z.__webglColorRenderbuffer[oe]);const I=n.get(y[oe]).__webglTexture;t.bindFramebuffer(i.FRAMEBUFFER,Z.__webglFramebuffer),i.framebufferTexture2D(i.DRAW_FRAMEBUFFER,i.COLOR_ATTACHMENT0+oe,i.TEXTURE_2D,I,0)}t.bindFramebuffer(i.DRAW_FRAMEBUFFER,Z.__webglMultisampledFramebuffer)}else if(u.depthBuffer&&u.storeMultisampledDepthBuffer===!1&&c){const y=u.stencilBuffer?i.DEPTH_STENCIL_ATTACHMENT:i.DEPTH_ATTACHMENT;i.invalidateFramebuffer(i.DRAW_FRAMEBUFFER,[y])}}}function je(u){return Math.min(r.maxSamples,u.samples)}function we(u){const y=n.get(u);return u.samples>0&&e.has("WEBGL_multisampled_render_to_texture")===!0&&y.__useRenderToTexture!==!1}function Mt(u){const y=o.render.frame;h.get(u)!==y&&(h.set(u,y),u.update())}function Oe(u,y){const x=u.colorSpace,N=u.format,U=u.type;return u.isCompressedTexture===!0||u.isVideoTexture===!0||x!==pc&&x!==Kr&&(yt.getTransfer(x)===Ft?(N!==or||U!==xi)&&Qe("WebGLTextures: sRGB encoded textures have to use RGBAFormat and UnsignedByteType."):wt("WebGLTextures: Unsupported texture color space:",x)),y}function $e(u){return typeof HTMLImageElement<"u"&&u instanceof HTMLImageElement?(l.width=u.naturalWidth||u.width,l.height=u.naturalHeight||u.height):typeof VideoFrame<"u"&&u instanceof VideoFrame?(l.width=u.displayWidth,l.height=u.displayHeight):(l.width=u.width,l.height=u.height),l}this.allocateTextureUnit=he,this.resetTextureUnits=K,this.getTextureUnits=se,this.setTextureUnits=de,this.setTexture2D=_e,this.setTexture2DArray=xe,this.setTexture3D=me,this.setTextureCube=Me,this.rebindTextures=Bt,this.setupRenderTarget=qt,this.updateRenderTargetMipmap=X,this.updateMultisampleRenderTarget=Ke,this.setupDepthRenderbuffer=Yt,this.setupFrameBufferTexture=bt,this.useMultisampledRTT=we,this.dispose=Y}function NT(i,e){function t(n,r=Kr){let s;const o=yt.getTransfer(r);if(n===xi)return i.UNSIGNED_BYTE;if(n===td)return i.UNSIGNED_SHORT_4_4_4_4;if(n===nd)return i.UNSIGNED_SHORT_5_5_5_1;if(n===L_)return i.UNSIGNED_INT_5_9_9_9_REV;if(n===D_)return i.UNSIGNED_INT_10F_11F_11F_REV;if(n===C_)return i.BYTE;if(n===P_)return i.SHORT;if(n===Aa)return i.UNSIGNED_SHORT;if(n===ed)return i.INT;if(n===cr)return i.UNSIGNED_INT;if(n===Vi)return i.FLOAT;if(n===ur)return i.HALF_FLOAT;if(n===I_)return i.ALPHA;if(n===N_)return i.RGB;if(n===or)return i.RGBA;if(n===ns)return i.DEPTH_COMPONENT;if(n===jr)return i.DEPTH_STENCIL;if(n===id)return i.RED;if(n===rd)return i.RED_INTEGER;if(n===ws)return i.RG;if(n===sd)return i.RG_INTEGER;if(n===od)return i.RGBA_INTEGER;if(n===ql||n===$l||n===Zl||n===Kl)if(o===Ft)if(s=e.get("WEBGL_compressed_texture_s3tc_srgb"),s!==null){if(n===ql)return s.COMPRESSED_SRGB_S3TC_DXT1_EXT;if(n===$l)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT;if(n===Zl)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT;if(n===Kl)return s.COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT}else return null;else if(s=e.get("WEBGL_compressed_texture_s3tc"),s!==null){if(n===ql)return s.COMPRESSED_RGB_S3TC_DXT1_EXT;if(n===$l)return s.COMPRESSED_RGBA_S3TC_DXT1_EXT;if(n===Zl)return s.COMPRESSED_RGBA_S3TC_DXT3_EXT;if(n===Kl)return s.COMPRESSED_RGBA_S3TC_DXT5_EXT}else return null;if(n===qh||n===$h||n===Zh||n===Kh)if(s=e.get("WEBGL_compressed_texture_pvrtc"),s!==null){if(n===qh)return s.COMPRESSED_RGB_PVRTC_4BPPV1_IMG;if(n===$h)return s.COMPRESSED_RGB_PVRTC_2BPPV1_IMG;if(n===Zh)return s.COMPRESSED_RGBA_PVRTC_4BPPV1_IMG;if(n===Kh)return s.COMPRESSED_RGBA_PVRTC_2BPPV1_IMG}else return null;if(n===Jh||n===jh||n===Qh||n===ef||n===tf||n===fc||n===nf)if(s=e.get("WEBGL_compressed_texture_etc"),s!==null){if(n===Jh||n===jh)return o===Ft?s.COMPRESSED_SRGB8_ETC2:s.COMPRESSED_RGB8_ETC2;if(n===Qh)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ETC2_EAC:s.COMPRESSED_RGBA8_ETC2_EAC;if(n===ef)return s.COMPRESSED_R11_EAC;if(n===tf)return s.COMPRESSED_SIGNED_R11_EAC;if(n===fc)return s.COMPRESSED_RG11_EAC;if(n===nf)return s.COMPRESSED_SIGNED_RG11_EAC}else return null;if(n===rf||n===sf||n===of||n===af||n===lf||n===cf||n===uf||n===hf||n===ff||n===df||n===pf||n===mf||n===gf||n===_f)if(s=e.get("WEBGL_compressed_texture_astc"),s!==null){if(n===rf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR:s.COMPRESSED_RGBA_ASTC_4x4_KHR;if(n===sf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_5x4_KHR:s.COMPRESSED_RGBA_ASTC_5x4_KHR;if(n===of)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_5x5_KHR:s.COMPRESSED_RGBA_ASTC_5x5_KHR;if(n===af)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_6x5_KHR:s.COMPRESSED_RGBA_ASTC_6x5_KHR;if(n===lf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_6x6_KHR:s.COMPRESSED_RGBA_ASTC_6x6_KHR;if(n===cf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x5_KHR:s.COMPRESSED_RGBA_ASTC_8x5_KHR;if(n===uf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x6_KHR:s.COMPRESSED_RGBA_ASTC_8x6_KHR;if(n===hf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_8x8_KHR:s.COMPRESSED_RGBA_ASTC_8x8_KHR;if(n===ff)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x5_KHR:s.COMPRESSED_RGBA_ASTC_10x5_KHR;if(n===df)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x6_KHR:s.COMPRESSED_RGBA_ASTC_10x6_KHR;if(n===pf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x8_KHR:s.COMPRESSED_RGBA_ASTC_10x8_KHR;if(n===mf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_10x10_KHR:s.COMPRESSED_RGBA_ASTC_10x10_KHR;if(n===gf)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_12x10_KHR:s.COMPRESSED_RGBA_ASTC_12x10_KHR;if(n===_f)return o===Ft?s.COMPRESSED_SRGB8_ALPHA8_ASTC_12x12_KHR:s.COMPRESSED_RGBA_ASTC_12x12_KHR}else return null;if(n===vf||n===xf||n===yf)if(s=e.get("EXT_texture_compression_bptc"),s!==null){if(n===vf)return o===Ft?s.COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT:s.COMPRESSED_RGBA_BPTC_UNORM_EXT;if(n===xf)return s.COMPRESSED_RGB_BPTC_SIGNED_FLOAT_EXT;if(n===yf)return s.COMPRESSED_RGB_BPTC_UNSIGNED_FLOAT_EXT}else return null;if(n===Sf||n===Mf||n===dc||n===bf)if(s=e.get("EXT_texture_compression_rgtc"),s!==null){if(n===Sf)return s.COMPRESSED_RED_RGTC1_EXT;if(n===Mf)return s.COMPRESSED_SIGNED_RED_RGTC1_EXT;if(n===dc)return s.COMPRESSED_RED_GREEN_RGTC2_EXT;if(n===bf)return s.COMPRESSED_SIGNED_RED_GREEN_RGTC2_EXT}else return null;return n===Eo?i.UNSIGNED_INT_24_8:i[n]!==void 0?i[n]:null}return{convert:t}}const UT=`
void main() {

	gl_Position = vec4( position, 1.0 );

}`,OT=`
uniform sampler2DArray depthColor;
uniform float depthWidth;
uniform float depthHeight;

void main() {

	vec2 coord = vec2( gl_FragCoord.x / depthWidth, gl_FragCoord.y / depthHeight );

	if ( coord.x >= 1.0 ) {

		gl_FragDepth = texture( depthColor, vec3( coord.x - 1.0, coord.y, 1 ) ).r;

	} else {

		gl_FragDepth = texture( depthColor, vec3( coord.x, coord.y, 0 ) ).r;

	}

}`;class FT{constructor(){this.texture=null,this.mesh=null,this.depthNear=0,this.depthFar=0}init(e,t){if(this.texture===null){const n=new K_(e.texture);(e.depthNear!==t.depthNear||e.depthFar!==t.depthFar)&&(this.depthNear=e.depthNear,this.depthFar=e.depthFar),this.texture=n}}getMesh(e){if(this.texture!==null&&this.mesh===null){const t=e.cameras[0].viewport,n=new is({vertexShader:UT,fragmentShader:OT,uniforms:{depthColor:{value:this.texture},depthWidth:{value:t.z},depthHeight:{value:t.w}}});this.mesh=new Ne(new Ts(20,20),n)}return this.mesh}reset(){this.texture=null,this.mesh=null}getDepthTexture(){return this.texture}}class kT extends rs{constructor(e,t){super();const n=this;let r=null,s=1,o=null,a="local-floor",c=1,l=null,h=null,d=null,f=null,p=null,m=null;const E=typeof XRWebGLBinding<"u",g=new FT,_={},M=t.getContextAttributes();let S=null,b=null;const C=[],R=[],v=new Ue;let A=null,B=null;const D=new Hi;D.viewport=new Wt;const O=new Hi;O.viewport=new Wt;const W=[D,O],j=new Vb;let F=null,Y=null;this.cameraAutoUpdate=!0,this.enabled=!1,this.isPresenting=!1,this.getController=function(ae){let _e=C[ae];return _e===void 0&&(_e=new zu,C[ae]=_e),_e.getTargetRaySpace()},this.getControllerGrip=function(ae){let _e=C[ae];return _e===void 0&&(_e=new zu,C[ae]=_e),_e.getGripSpace()},this.getHand=function(ae){let _e=C[ae];return _e===void 0&&(_e=new zu,C[ae]=_e),_e.getHandSpace()};function ie(ae){const _e=R.indexOf(ae.inputSource);if(_e===-1)return;const xe=C[_e];xe!==void 0&&(xe.update(ae.inputSource,ae.frame,l||o),xe.dispatchEvent({type:ae.type,data:ae.inputSource}))}function $(){r.removeEventListener("select",ie),r.removeEventListener("selectstart",ie),r.removeEventListener("selectend",ie),r.removeEventListener("squeeze",ie),r.removeEventListener("squeezestart",ie),r.removeEventListener("squeezeend",ie),r.removeEventListener("end",$),r.removeEventListener("inputsourceschange",re);for(let ae=0;ae<C.length;ae++){const _e=R[ae];_e!==null&&(R[ae]=null,C[ae].disconnect(_e))}F=null,Y=null,g.reset();for(const ae in _)delete _[ae];if(e.setRenderTarget(S),p=null,f=null,d=null,r=null,b=null,he.stop(),n.isPresenting=!1,e.setPixelRatio(A),e.setSize(v.width,v.height,!1),B!==null){const ae=B.camera;ae.fov=B.fov,ae.zoom=B.zoom,ae.updateProjectionMatrix(),B=null}n.dispatchEvent({type:"sessionend"})}this.setFramebufferScaleFactor=function(ae){s=ae,n.isPresenting===!0&&Qe("WebXRManager: Cannot change framebuffer scale while presenting.")},this.setReferenceSpaceType=function(ae){a=ae,n.isPresenting===!0&&Qe("WebXRManager: Cannot change reference space type while presenting.")},this.getReferenceSpace=function(){return l||o},this.setReferenceSpace=function(ae){l=ae},this.getBaseLayer=function(){return f!==null?f:p},this.getBinding=function(){return d===null&&E&&(d=new XRWebGLBinding(r,t)),d},this.getFrame=function(){return m},this.getSession=function(){return r},this.setSession=async function(ae){if(r=ae,r!==null){if(S=e.getRenderTarget(),r.addEventListener("select",ie),r.addEventListener("selectstart",ie),r.addEventListener("selectend",ie),r.addEventListener("squeeze",ie),r.addEventListener("squeezestart",ie),r.addEventListener("squeezeend",ie),r.addEventListener("end",$),r.addEventListener("inputsourceschange",re),M.xrCompatible!==!0&&await t.makeXRCompatible(),A=e.getPixelRatio(),e.getSize(v),E&&"createProjectionLayer"in XRWebGLBinding.prototype){let xe=null,me=null,Me=null;M.depth&&(Me=M.stencil?t.DEPTH24_STENCIL8:t.DEPTH_COMPONENT24,xe=M.stencil?jr:ns,me=M.stencil?Eo:cr);const ze={colorFormat:t.RGBA8,depthFormat:Me,scaleFactor:s};d=this.getBinding(),f=d.createProjectionLayer(ze),r.updateRenderState({layers:[f]}),e.setPixelRatio(1),e.setSize(f.textureWidth,f.textureHeight,!1),b=new ar(f.textureWidth,f.textureHeight,{format:or,type:xi,depthTexture:new wo(f.textureWidth,f.textureHeight,me,void 0,void 0,void 0,void 0,void 0,void 0,xe),stencilBuffer:M.stencil,colorSpace:e.outputColorSpace,samples:M.antialias?4:0,resolveDepthBuffer:f.ignoreDepthValues===!1,resolveStencilBuffer:f.ignoreDepthValues===!1,storeMultisampledDepthBuffer:f.ignoreDepthValues===!1,storeMultisampledStencilBuffer:f.ignoreDepthValues===!1})}else{const xe={antialias:M.antialias,alpha:!0,depth:M.depth,stencil:M.stencil,framebufferScaleFactor:s};p=new XRWebGLLayer(r,t,xe),r.updateRenderState({baseLayer:p}),e.setPixelRatio(1),e.setSize(p.framebufferWidth,p.framebufferHeight,!1),b=new ar(p.framebufferWidth,p.framebufferHeight,{format:or,type:xi,colorSpace:e.outputColorSpace,stencilBuffer:M.stencil,resolveDepthBuffer:p.ignoreDepthValues===!1,resolveStencilBuffer:p.ignoreDepthValues===!1,storeMultisampledDepthBuffer:p.ignoreDepthValues===!1,storeMultisampledStencilBuffer:p.ignoreDepthValues===!1})}b.isXRRenderTarget=!0,this.setFoveation(c),l=null,o=await r.requestReferenceSpace(a),he.setContext(r),he.start(),n.isPresenting=!0,n.dispatchEvent({type:"sessionstart"})}},this.getEnvironmentBlendMode=function(){if(r!==null)return r.environmentBlendMode},this.getDepthTexture=function(){return g.getDepthTexture()};function re(ae){for(let _e=0;_e<ae.removed.length;_e++){const xe=ae.removed[_e],me=R.indexOf(xe);me>=0&&(R[me]=null,C[me].disconnect(xe))}for(let _e=0;_e<ae.added.length;_e++){const xe=ae.added[_e];let me=R.indexOf(xe);if(me===-1){for(let ze=0;ze<C.length;ze++)if(ze>=R.length){R.push(xe),me=ze;break}else if(R[ze]===null){R[ze]=xe,me=ze;break}if(me===-1)break}const Me=C[me];Me&&Me.connect(xe)}}function ne(ae,_e){_e===null?ae.matrixWorld.copy(ae.matrix):ae.matrixWorld.multiplyMatrices(_e.matrixWorld,ae.matrix),ae.matrixWorldInverse.copy(ae.matrixWorld).invert()}this.updateCamera=function(ae){if(r===null)return;let _e=ae.near,xe=ae.far;g.texture!==null&&(g.depthNear>0&&(_e=g.depthNear),g.depthFar>0&&(xe=g.depthFar)),j.near=O.near=D.near=_e,j.far=O.far=D.far=xe,(F!==j.near||Y!==j.far)&&(r.updateRenderState({depthNear:j.near,depthFar:j.far}),F=j.near,Y=j.far),j.layers.mask=ae.layers.mask|6,D.layers.mask=j.layers.mask&-5,O.layers.mask=j.layers.mask&-3;const me=ae.parent,Me=j.cameras;ne(j,me);for(let ze=0;ze<Me.length;ze++)ne(Me[ze],me);j.projectionMatrix.copy(D.projectionMatrix),j.projectionMatrixInverse.copy(D.projectionMatrixInverse),B===null&&ae.isPerspectiveCamera&&(B={camera:ae,fov:ae.fov,zoom:ae.zoom}),K(ae,j,me)};function K(ae,_e,xe){xe===null?ae.matrix.copy(_e.matrixWorld):(ae.matrix.copy(xe.matrixWorld),ae.matrix.invert(),ae.matrix.multiply(_e.matrixWorld)),ae.matrix.decompose(ae.position,ae.quaternion,ae.scale),ae.updateMatrixWorld(!0),ae.projectionMatrix.copy(_e.projectionMatrix),ae.projectionMatrixInverse.copy(_e.projectionMatrixInverse),ae.isPerspectiveCamera&&(ae.fov=Ra*2*Math.atan(1/ae.projectionMatrix.elements[5]),ae.zoom=1)}this.getCamera=function(){return j},this.getFoveation=function(){if(!(f===null&&p===null))return c},this.setFoveation=function(ae){c=ae,f!==null&&(f.fixedFoveation=ae),p!==null&&p.fixedFoveation!==void 0&&(p.fixedFoveation=ae)},this.hasDepthSensing=function(){return g.texture!==null},this.getDepthSensingMesh=function(){return g.getMesh(j)},this.getCameraTexture=function(ae){return _[ae]};let se=null;function de(ae,_e){if(h=_e.getViewerPose(l||o),m=_e,h!==null){const xe=h.views;p!==null&&(e.setRenderTargetFramebuffer(b,p.framebuffer),e.setRenderTarget(b));let me=!1;xe.length!==j.cameras.length&&(j.cameras.length=0,me=!0);for(let ke=0;ke<xe.length;ke++){const rt=xe[ke];let Ye=null;if(p!==null)Ye=p.getViewport(rt);else{const Tt=d.getViewSubImage(f,rt);Ye=Tt.viewport,ke===0&&(e.setRenderTargetTextures(b,Tt.colorTexture,Tt.depthStencilTexture),e.setRenderTarget(b))}let Je=W[ke];Je===void 0&&(Je=new Hi,Je.layers.enable(ke),Je.viewport=new Wt,W[ke]=Je),Je.matrix.fromArray(rt.transform.matrix),Je.matrix.decompose(Je.position,Je.quaternion,Je.scale),Je.projectionMatrix.fromArray(rt.projectionMatrix),Je.projectionMatrixInverse.copy(Je.projectionMatrix).invert(),Je.viewport.set(Ye.x,Ye.y,Ye.width,Ye.height),ke===0&&(j.matrix.copy(Je.matrix),j.matrix.decompose(j.position,j.quaternion,j.scale)),me===!0&&j.cameras.push(Je)}const Me=r.enabledFeatures;if(Me&&Me.includes("depth-sensing")&&r.depthUsage=="gpu-optimized"&&E){d=n.getBinding();const ke=d.getDepthInformation(xe[0]);ke&&ke.isValid&&ke.texture&&g.init(ke,r.renderState)}if(Me&&Me.includes("camera-access")&&E){e.state.unbindTexture(),d=n.getBinding();for(let ke=0;ke<xe.length;ke++){const rt=xe[ke].camera;if(rt){let Ye=_[rt];Ye||(Ye=new K_,_[rt]=Ye);const Je=d.getCameraImage(rt);Ye.sourceTexture=Je}}}}for(let xe=0;xe<C.length;xe++){const me=R[xe],Me=C[xe];me!==null&&Me!==void 0&&Me.update(me,_e,l||o)}se&&se(ae,_e),_e.detectedPlanes&&n.dispatchEvent({type:"planesdetected",data:_e}),m=null}const he=new hv;he.setAnimationLoop(de),this.setAnimationLoop=function(ae){se=ae},this.dispose=function(){}}}const BT=new St,Sv=new at;Sv.set(-1,0,0,0,1,0,0,0,1);function zT(i,e){function t(g,_){g.matrixAutoUpdate===!0&&g.updateMatrix(),_.value.copy(g.matrix)}function n(g,_){_.color.getRGB(g.fogColor.value,ov(i)),_.isFog?(g.fogNear.value=_.near,g.fogFar.value=_.far):_.isFogExp2&&(g.fogDensity.value=_.density)}function r(g,_,M,S,b){_.isNodeMaterial?_.uniformsNeedUpdate=!1:_.isMeshBasicMaterial?s(g,_):_.isMeshLambertMaterial?(s(g,_),_.envMap&&(g.envMapIntensity.value=_.envMapIntensity)):_.isMeshToonMaterial?(s(g,_),d(g,_)):_.isMeshPhongMaterial?(s(g,_),h(g,_),_.envMap&&(g.envMapIntensity.value=_.envMapIntensity)):_.isMeshStandardMaterial?(s(g,_),f(g,_),_.isMeshPhysicalMaterial&&p(g,_,b)):_.isMeshMatcapMaterial?(s(g,_),m(g,_)):_.isMeshDepthMaterial?s(g,_):_.isMeshDistanceMaterial?(s(g,_),E(g,_)):_.isMeshNormalMaterial?s(g,_):_.isLineBasicMaterial?(o(g,_),_.isLineDashedMaterial&&a(g,_)):_.isPointsMaterial?c(g,_,M,S):_.isSpriteMaterial?l(g,_):_.isShadowMaterial?(g.color.value.copy(_.color),g.opacity.value=_.opacity):_.isShaderMaterial&&(_.uniformsNeedUpdate=!1)}function s(g,_){g.opacity.value=_.opacity,_.color&&g.diffuse.value.copy(_.color),_.emissive&&g.emissive.value.copy(_.emissive).multiplyScalar(_.emissiveIntensity),_.map&&(g.map.value=_.map,t(_.map,g.mapTransform)),_.alphaMap&&(g.alphaMap.value=_.alphaMap,t(_.alphaMap,g.alphaMapTransform)),_.bumpMap&&(g.bumpMap.value=_.bumpMap,t(_.bumpMap,g.bumpMapTransform),g.bumpScale.value=_.bumpScale,_.side===ui&&(g.bumpScale.value*=-1)),_.normalMap&&(g.normalMap.value=_.normalMap,t(_.normalMap,g.normalMapTransform),g.normalScale.value.copy(_.normalScale),_.side===ui&&g.normalScale.value.negate()),_.displacementMap&&(g.displacementMap.value=_.displacementMap,t(_.displacementMap,g.displacementMapTransform),g.displacementScale.value=_.displacementScale,g.displacementBias.value=_.displacementBias),_.emissiveMap&&(g.emissiveMap.value=_.emissiveMap,t(_.emissiveMap,g.emissiveMapTransform)),_.specularMap&&(g.specularMap.value=_.specularMap,t(_.specularMap,g.specularMapTransform)),_.alphaTest>0&&(g.alphaTest.value=_.alphaTest);const M=e.get(_),S=M.envMap,b=M.envMapRotation;S&&(g.envMap.value=S,g.envMapRotation.value.setFromMatrix4(BT.makeRotationFromEuler(b)).transpose(),S.isCubeTexture&&S.isRenderTargetTexture===!1&&g.envMapRotation.value.premultiply(Sv),g.reflectivity.value=_.reflectivity,g.ior.value=_.ior,g.refractionRatio.value=_.refractionRatio),_.lightMap&&(g.lightMap.value=_.lightMap,g.lightMapIntensity.value=_.lightMapIntensity,t(_.lightMap,g.lightMapTransform)),_.aoMap&&(g.aoMap.value=_.aoMap,g.aoMapIntensity.value=_.aoMapIntensity,t(_.aoMap,g.aoMapTransform))}function o(g,_){g.diffuse.value.copy(_.color),g.opacity.value=_.opacity,_.map&&(g.map.value=_.map,t(_.map,g.mapTransform))}function a(g,_){g.dashSize.value=_.dashSize,g.totalSize.value=_.dashSize+_.gapSize,g.scale.value=_.scale}function c(g,_,M,S){g.diffuse.value.copy(_.color),g.opacity.value=_.opacity,g.size.value=_.size*M,g.scale.value=S*.5,_.map&&(g.map.value=_.map,t(_.map,g.uvTransform)),_.alphaMap&&(g.alphaMap.value=_.alphaMap,t(_.alphaMap,g.alphaMapTransform)),_.alphaTest>0&&(g.alphaTest.value=_.alphaTest)}function l(g,_){g.diffuse.value.copy(_.color),g.opacity.value=_.opacity,g.rotation.value=_.rotation,_.map&&(g.map.value=_.map,t(_.map,g.mapTransform)),_.alphaMap&&(g.alphaMap.value=_.alphaMap,t(_.alphaMap,g.alphaMapTransform)),_.alphaTest>0&&(g.alphaTest.value=_.alphaTest)}function h(g,_){g.specular.value.copy(_.specular),g.shininess.value=Math.max(_.shininess,1e-4)}function d(g,_){_.gradientMap&&(g.gradientMap.value=_.gradientMap)}function f(g,_){g.metalness.value=_.metalness,_.metalnessMap&&(g.metalnessMap.value=_.metalnessMap,t(_.metalnessMap,g.metalnessMapTransform)),g.roughness.value=_.roughness,_.roughnessMap&&(g.roughnessMap.value=_.roughnessMap,t(_.roughnessMap,g.roughnessMapTransform)),_.envMap&&(g.envMapIntensity.value=_.envMapIntensity)}function p(g,_,M){g.ior.value=_.ior,_.diffuseRoughness>0&&(g.diffuseRoughness.value=_.diffuseRoughness,_.diffuseRoughnessMap&&(g.diffuseRoughnessMap.value=_.diffuseRoughnessMap,t(_.diffuseRoughnessMap,g.diffuseRoughnessMapTransform))),_.sheen>0&&(g.sheenColor.value.copy(_.sheenColor).multiplyScalar(_.sheen),g.sheenRoughness.value=_.sheenRoughness,_.sheenColorMap&&(g.sheenColorMap.value=_.sheenColorMap,t(_.sheenColorMap,g.sheenColorMapTransform)),_.sheenRoughnessMap&&(g.sheenRoughnessMap.value=_.sheenRoughnessMap,t(_.sheenRoughnessMap,g.sheenRoughnessMapTransform))),_.clearcoat>0&&(g.clearcoat.value=_.clearcoat,g.clearcoatRoughness.value=_.clearcoatRoughness,_.clearcoatMap&&(g.clearcoatMap.value=_.clearcoatMap,t(_.clearcoatMap,g.clearcoatMapTransform)),_.clearcoatRoughnessMap&&(g.clearcoatRoughnessMap.value=_.clearcoatRoughnessMap,t(_.clearcoatRoughnessMap,g.clearcoatRoughnessMapTransform)),_.clearcoatNormalMap&&(g.clearcoatNormalMap.value=_.clearcoatNormalMap,t(_.clearcoatNormalMap,g.clearcoatNormalMapTransform),g.clearcoatNormalScale.value.copy(_.clearcoatNormalScale),_.side===ui&&g.clearcoatNormalScale.value.negate())),_.dispersion>0&&(g.dispersion.value=_.dispersion),_.retroreflectivity>0&&(g.retroreflectivity.value=_.retroreflectivity),_.iridescence>0&&(g.iridescence.value=_.iridescence,g.iridescenceIOR.value=_.iridescenceIOR,g.iridescenceThicknessMinimum.value=_.iridescenceThicknessMinimum,g.iridescenceThicknessMaximum.value=_.iridescenceThicknessMaximum,_.iridescenceMap&&(g.iridescenceMap.value=_.iridescenceMap,t(_.iridescenceMap,g.iridescenceMapTransform)),_.iridescenceThicknessMap&&(g.iridescenceThicknessMap.value=_.iridescenceThicknessMap,t(_.iridescenceThicknessMap,g.iridescenceThicknessMapTransform))),_.transmission>0&&(g.transmission.value=_.transmission,g.transmissionSamplerMap.value=M.texture,g.transmissionSamplerSize.value.set(M.width,M.height),_.transmissionMap&&(g.transmissionMap.value=_.transmissionMap,t(_.transmissionMap,g.transmissionMapTransform)),g.thickness.value=_.thickness,_.thicknessMap&&(g.thicknessMap.value=_.thicknessMap,t(_.thicknessMap,g.thicknessMapTransform)),g.attenuationDistance.value=_.attenuationDistance,g.attenuationColor.value.copy(_.attenuationColor)),_.anisotropy>0&&(g.anisotropyVector.value.set(_.anisotropy*Math.cos(_.anisotropyRotation),_.anisotropy*Math.sin(_.anisotropyRotation)),_.anisotropyMap&&(g.anisotropyMap.value=_.anisotropyMap,t(_.anisotropyMap,g.anisotropyMapTransform))),g.specularIntensity.value=_.specularIntensity,g.specularColor.value.copy(_.specularColor),_.specularColorMap&&(g.specularColorMap.value=_.specularColorMap,t(_.specularColorMap,g.specularColorMapTransform)),_.specularIntensityMap&&(g.specularIntensityMap.value=_.specularIntensityMap,t(_.specularIntensityMap,g.specularIntensityMapTransform))}function m(g,_){_.matcap&&(g.matcap.value=_.matcap)}function E(g,_){const M=e.get(_).light;g.referencePosition.value.setFromMatrixPosition(M.matrixWorld),g.nearDistance.value=M.shadow.camera.near,g.farDistance.value=M.shadow.camera.far}return{refreshFogUniforms:n,refreshMaterialUniforms:r}}function HT(i,e,t,n){let r={},s={};function o(M,S){const b=S.program;n.uniformBlockBinding(M,b,r[M.id])}function a(M,S){let b=r[M.id];b===void 0&&(m(M),b=c(M),r[M.id]=b,M.addEventListener("dispose",g));const C=S.program;n.updateUBOMapping(M,C);const R=e.render.frame;s[M.id]!==R&&(l(M),s[M.id]=R)}function c(M){const S=i.createBuffer(),b=M.__size,C=M.usage;return i.bindBuffer(i.UNIFORM_BUFFER,S),i.bufferData(i.UNIFORM_BUFFER,b,C),i.bindBuffer(i.UNIFORM_BUFFER,null),S}function l(M){const S=r[M.id],b=M.uniforms,C=M.__cache;i.bindBuffer(i.UNIFORM_BUFFER,S);for(let R=0,v=b.length;R<v;R++){const A=b[R];if(Array.isArray(A))for(let B=0,D=A.length;B<D;B++)h(A[B],R,B,C);else h(A,R,0,C)}i.bindBuffer(i.UNIFORM_BUFFER,null)}function h(M,S,b,C){if(f(M,S,b,C)===!0){const R=M.__offset,v=M.value;if(Array.isArray(v)){let A=0;for(let B=0;B<v.length;B++){const D=v[B],O=E(D,!0);d(D,M.__data,A),A+=O.storage/Float32Array.BYTES_PER_ELEMENT}}else d(v,M.__data,0);i.bufferSubData(i.UNIFORM_BUFFER,R,M.__data)}}function d(M,S,b){typeof M=="number"||typeof M=="boolean"?S[b]=M:M.isMatrix3?(S[b]=M.elements[0],S[b+1]=M.elements[1],S[b+2]=M.elements[2],S[b+3]=0,S[b+4]=M.elements[3],S[b+5]=M.elements[4],S[b+6]=M.elements[5],S[b+7]=0,S[b+8]=M.elements[6],S[b+9]=M.elements[7],S[b+10]=M.elements[8],S[b+11]=0):ArrayBuffer.isView(M)?S.set(M.subarray(0,S.length-b),b):M.toArray(S,b)}function f(M,S,b,C){const R=M.value,v=S+"_"+b;if(Array.isArray(R)){C[v]===void 0&&(C[v]=[]);const A=C[v];let B=!1;for(let D=0;D<R.length;D++)p(R[D],A,D)===!0&&(B=!0);return B}return p(R,C,v)}function p(M,S,b){if(S[b]===void 0)return typeof M=="number"||typeof M=="boolean"?S[b]=M:ArrayBuffer.isView(M)?S[b]=M.slice():S[b]=M.clone(),!0;{const C=S[b];if(typeof M=="number"||typeof M=="boolean"){if(C!==M)return S[b]=M,!0}else{if(ArrayBuffer.isView(M))return!0;if(C.equals(M)===!1)return C.copy(M),!0}}return!1}function m(M){const S=M.uniforms;let b=0;const C=16;for(let v=0,A=S.length;v<A;v++){const B=Array.isArray(S[v])?S[v]:[S[v]];for(let D=0,O=B.length;D<O;D++){const W=B[D],j=Array.isArray(W.value)?W.value:[W.value],F=Array.isArray(S[v])||Array.isArray(W.value);let Y=b;for(let $=0,re=j.length;$<re;$++){const ne=j[$],K=E(ne,F),se=b%C,de=se%K.boundary,he=se+de;b+=de,he!==0&&C-he<K.storage&&(b+=C-he),$===0&&(Y=b),b+=K.storage}const ie=W.type==="int"?Int32Array:W.type==="uint"?Uint32Array:Float32Array;W.__data=new ie((b-Y)/Float32Array.BYTES_PER_ELEMENT),W.__offset=Y}}const R=b%C;return R>0&&(b+=C-R),M.__size=b,M.__cache={},this}function E(M,S){const b={boundary:0,storage:0};return typeof M=="number"||typeof M=="boolean"?(b.boundary=4,b.storage=4):M.isVector2?(b.boundary=8,b.storage=8):M.isVector3||M.isColor?(b.boundary=16,b.storage=12):M.isVector4?(b.boundary=16,b.storage=16):M.isMatrix3?(b.boundary=16,b.storage=48):M.isMatrix4?(b.boundary=16,b.storage=64):M.isTexture?Qe("WebGLRenderer: Texture samplers can not be part of an uniforms group."):ArrayBuffer.isView(M)?(b.boundary=16,b.storage=M.byteLength):Qe("WebGLRenderer: Unsupported uniform value type.",M),S===!0&&(b.boundary=16,b.storage=Math.ceil(b.storage/16)*16),b}function g(M){const S=M.target;S.removeEventListener("dispose",g),i.deleteBuffer(r[S.id]),delete r[S.id],delete s[S.id]}function _(){for(const M in r)i.deleteBuffer(r[M]);r={},s={}}return{bind:o,update:a,dispose:_}}const GT=new Uint16Array([12469,15057,12620,14925,13266,14620,13807,14376,14323,13990,14545,13625,14713,13328,14840,12882,14931,12528,14996,12233,15039,11829,15066,11525,15080,11295,15085,10976,15082,10705,15073,10495,13880,14564,13898,14542,13977,14430,14158,14124,14393,13732,14556,13410,14702,12996,14814,12596,14891,12291,14937,11834,14957,11489,14958,11194,14943,10803,14921,10506,14893,10278,14858,9960,14484,14039,14487,14025,14499,13941,14524,13740,14574,13468,14654,13106,14743,12678,14818,12344,14867,11893,14889,11509,14893,11180,14881,10751,14852,10428,14812,10128,14765,9754,14712,9466,14764,13480,14764,13475,14766,13440,14766,13347,14769,13070,14786,12713,14816,12387,14844,11957,14860,11549,14868,11215,14855,10751,14825,10403,14782,10044,14729,9651,14666,9352,14599,9029,14967,12835,14966,12831,14963,12804,14954,12723,14936,12564,14917,12347,14900,11958,14886,11569,14878,11247,14859,10765,14828,10401,14784,10011,14727,9600,14660,9289,14586,8893,14508,8533,15111,12234,15110,12234,15104,12216,15092,12156,15067,12010,15028,11776,14981,11500,14942,11205,14902,10752,14861,10393,14812,9991,14752,9570,14682,9252,14603,8808,14519,8445,14431,8145,15209,11449,15208,11451,15202,11451,15190,11438,15163,11384,15117,11274,15055,10979,14994,10648,14932,10343,14871,9936,14803,9532,14729,9218,14645,8742,14556,8381,14461,8020,14365,7603,15273,10603,15272,10607,15267,10619,15256,10631,15231,10614,15182,10535,15118,10389,15042,10167,14963,9787,14883,9447,14800,9115,14710,8665,14615,8318,14514,7911,14411,7507,14279,7198,15314,9675,15313,9683,15309,9712,15298,9759,15277,9797,15229,9773,15166,9668,15084,9487,14995,9274,14898,8910,14800,8539,14697,8234,14590,7790,14479,7409,14367,7067,14178,6621,15337,8619,15337,8631,15333,8677,15325,8769,15305,8871,15264,8940,15202,8909,15119,8775,15022,8565,14916,8328,14804,8009,14688,7614,14569,7287,14448,6888,14321,6483,14088,6171,15350,7402,15350,7419,15347,7480,15340,7613,15322,7804,15287,7973,15229,8057,15148,8012,15046,7846,14933,7611,14810,7357,14682,7069,14552,6656,14421,6316,14251,5948,14007,5528,15356,5942,15356,5977,15353,6119,15348,6294,15332,6551,15302,6824,15249,7044,15171,7122,15070,7050,14949,6861,14818,6611,14679,6349,14538,6067,14398,5651,14189,5311,13935,4958,15359,4123,15359,4153,15356,4296,15353,4646,15338,5160,15311,5508,15263,5829,15188,6042,15088,6094,14966,6001,14826,5796,14678,5543,14527,5287,14377,4985,14133,4586,13869,4257,15360,1563,15360,1642,15358,2076,15354,2636,15341,3350,15317,4019,15273,4429,15203,4732,15105,4911,14981,4932,14836,4818,14679,4621,14517,4386,14359,4156,14083,3795,13808,3437,15360,122,15360,137,15358,285,15355,636,15344,1274,15322,2177,15281,2765,15215,3223,15120,3451,14995,3569,14846,3567,14681,3466,14511,3305,14344,3121,14037,2800,13753,2467,15360,0,15360,1,15359,21,15355,89,15346,253,15325,479,15287,796,15225,1148,15133,1492,15008,1749,14856,1882,14685,1886,14506,1783,14324,1608,13996,1398,13702,1183]);let er=null;function VT(){return er===null&&(er=new Y_(GT,16,16,ws,ur),er.name="DFG_LUT",er.minFilter=ci,er.magFilter=ci,er.wrapS=wr,er.wrapT=wr,er.generateMipmaps=!1,er.needsUpdate=!0),er}class WT{constructor(e={}){const{canvas:t=cM(),context:n=null,depth:r=!0,stencil:s=!1,alpha:o=!1,antialias:a=!1,premultipliedAlpha:c=!0,preserveDrawingBuffer:l=!1,powerPreference:h="default",failIfMajorPerformanceCaveat:d=!1,reversedDepthBuffer:f=!1,outputBufferType:p=xi}=e;this.isWebGLRenderer=!0;let m;if(n!==null){if(typeof WebGLRenderingContext<"u"&&n instanceof WebGLRenderingContext)throw new Error("THREE.WebGLRenderer: WebGL 1 is not supported since r163.");m=n.getContextAttributes().alpha}else m=o;const E=p,g=new Set([od,sd,rd]),_=new Set([xi,cr,Aa,Eo,td,nd]),M=new Uint32Array(4),S=new Int32Array(4),b={textures:[],min:[],max:[],resolution:[]};let C=null,R=null;const v=[],A=[];let B=null;this.domElement=t,this.debug={checkShaderErrors:!0,diagnostics:{keywords:!1},onShaderError:null},this.autoClear=!0,this.autoClearColor=!0,this.autoClearDepth=!0,this.autoClearStencil=!0,this.sortObjects=!0,this.clippingPlanes=[],this.localClippingEnabled=!1,this.toneMapping=Rr,this.toneMappingExposure=1,this.transmissionResolutionScale=1;const D=this;let O=!1,W=null,j=null,F=null,Y=null;this._outputColorSpace=Ri;let ie=0,$=0,re=null,ne=-1,K=null;const se=new Wt,de=new Wt;let he=null;const ae=new ft(0);let _e=0,xe=t.width,me=t.height,Me=1,ze=null,tt=null;const ke=new Wt(0,0,xe,me),rt=new Wt(0,0,xe,me);let Ye=!1;const Je=new Ca,Tt=new fd;let Rt=!1,It=!1;const bt=new St,an=new H,ht=new Wt,Yt={background:null,fog:null,environment:null,overrideMaterial:null,isScene:!0};let Bt=!1;function qt(){return re===null?Me:1}let X=n;function Te(L,J){return t.getContext(L,J)}let Ke,je,we,Mt,Oe,$e,u,y,x,N,U,z,Z,V,q,oe,I,Q,te,ye,pe,ve,Ee;try{const L={alpha:!0,depth:r,stencil:s,antialias:a,premultipliedAlpha:c,preserveDrawingBuffer:l,powerPreference:h,failIfMajorPerformanceCaveat:d};if("setAttribute"in t&&t.setAttribute("data-engine",`three.js r${jf}`),t.addEventListener("webglcontextlost",We,!1),t.addEventListener("webglcontextrestored",nt,!1),t.addEventListener("webglcontextcreationerror",Pe,!1),X===null){const J="webgl2";if(X=Te(J,L),X===null)throw Te(J)?new Error("THREE.WebGLRenderer: Error creating WebGL context with your selected attributes."):new Error("THREE.WebGLRenderer: Error creating WebGL context.")}Fe()}catch(L){throw t.removeEventListener("webglcontextlost",We,!1),t.removeEventListener("webglcontextrestored",nt,!1),t.removeEventListener("webglcontextcreationerror",Pe,!1),wt("WebGLRenderer: "+L.message),L}function Fe(){Ke=new q1(X),Ke.init(),pe=new NT(X,Ke),je=new O1(X,Ke,e,pe),we=new DT(X,Ke),je.reversedDepthBuffer&&f&&we.buffers.depth.setReversed(!0),j=X.createFramebuffer(),F=X.createFramebuffer(),Y=X.createFramebuffer(),Mt=new K1(X),Oe=new vT,$e=new IT(X,Ke,we,Oe,je,pe,Mt),u=new Y1(D),y=new jb(X),ve=new N1(X,y),x=new $1(X,y,Mt,ve),N=new j1(X,x,y,ve,Mt),Q=new J1(X,je,$e),q=new F1(Oe),U=new _T(D,u,Ke,je,ve,q),z=new zT(D,Oe),Z=new yT,V=new AT(Ke),I=new I1(D,u,we,N,m,c),oe=new LT(D,N,je),Ee=new HT(X,Mt,je,we),te=new U1(X,Ke,Mt),ye=new Z1(X,Ke,Mt),Mt.programs=U.programs,D.capabilities=je,D.extensions=Ke,D.properties=Oe,D.renderLists=Z,D.shadowMap=oe,D.state=we,D.info=Mt}E!==xi&&(B=new eA(E,t.width,t.height,a,r,s));const Se=new kT(D,X);this.xr=Se,this.getContext=function(){return X},this.getContextAttributes=function(){return X.getContextAttributes()},this.forceContextLoss=function(){const L=Ke.get("WEBGL_lose_context");L&&L.loseContext()},this.forceContextRestore=function(){const L=Ke.get("WEBGL_lose_context");L&&L.restoreContext()},this.getPixelRatio=function(){return Me},this.setPixelRatio=function(L){L!==void 0&&(Me=L,this.setSize(xe,me,!1))},this.getSize=function(L){return L.set(xe,me)},this.setSize=function(L,J,fe=!0){if(Se.isPresenting){Qe("WebGLRenderer: Can't change size while VR device is presenting.");return}xe=L,me=J,t.width=Math.floor(L*Me),t.height=Math.floor(J*Me),fe===!0&&(t.style.width=L+"px",t.style.height=J+"px"),B!==null&&B.setSize(t.width,t.height),this.setViewport(0,0,L,J)},this.getDrawingBufferSize=function(L){return L.set(xe*Me,me*Me).floor()},this.setDrawingBufferSize=function(L,J,fe){xe=L,me=J,Me=fe,t.width=Math.floor(L*fe),t.height=Math.floor(J*fe),this.setViewport(0,0,L,J)},this.setEffects=function(L){if(E===xi){wt("WebGLRenderer: setEffects() requires outputBufferType set to HalfFloatType or FloatType.");return}if(L){for(let J=0;J<L.length;J++)if(L[J].isOutputPass===!0){Qe("WebGLRenderer: OutputPass is not needed in setEffects(). Tone mapping and color space conversion are applied automatically.");break}}B.setEffects(L||[])},this.getCurrentViewport=function(L){return L.copy(se)},this.getViewport=function(L){return L.copy(ke)},this.setViewport=function(L,J,fe,le){L.isVector4?ke.set(L.x,L.y,L.z,L.w):ke.set(L,J,fe,le),we.viewport(se.copy(ke).multiplyScalar(qt()).round())},this.getScissor=function(L){return L.copy(rt)},this.setScissor=function(L,J,fe,le){L.isVector4?rt.set(L.x,L.y,L.z,L.w):rt.set(L,J,fe,le),we.scissor(de.copy(rt).multiplyScalar(qt()).round())},this.getScissorTest=function(){return Ye},this.setScissorTest=function(L){we.setScissorTest(Ye=L)},this.setOpaqueSort=function(L){ze=L},this.setTransparentSort=function(L){tt=L},this.getClearColor=function(L){return L.copy(I.getClearColor())},this.setClearColor=function(){I.setClearColor(...arguments)},this.getClearAlpha=function(){return I.getClearAlpha()},this.setClearAlpha=function(){I.setClearAlpha(...arguments)},this.clear=function(L=!0,J=!0,fe=!0){let le=0;if(L){let ce=!1;if(re!==null){const Re=re.texture.format;ce=g.has(Re)}if(ce){const Re=re.texture.type,Le=_.has(Re),Ce=I.getClearColor(),Ie=I.getClearAlpha(),qe=Ce.r,it=Ce.g,dt=Ce.b;Le?(M[0]=qe,M[1]=it,M[2]=dt,M[3]=Ie,X.clearBufferuiv(X.COLOR,0,M)):(S[0]=qe,S[1]=it,S[2]=dt,S[3]=Ie,X.clearBufferiv(X.COLOR,0,S))}else le|=X.COLOR_BUFFER_BIT}J&&(le|=X.DEPTH_BUFFER_BIT,this.state.buffers.depth.setMask(!0)),fe&&(le|=X.STENCIL_BUFFER_BIT,this.state.buffers.stencil.setMask(4294967295)),le!==0&&X.clear(le)},this.clearColor=function(){this.clear(!0,!1,!1)},this.clearDepth=function(){this.clear(!1,!0,!1)},this.clearStencil=function(){this.clear(!1,!1,!0)},this.setNodesHandler=function(L){L.setRenderer(this),W=L},this.dispose=function(){t.removeEventListener("webglcontextlost",We,!1),t.removeEventListener("webglcontextrestored",nt,!1),t.removeEventListener("webglcontextcreationerror",Pe,!1),I.dispose(),Z.dispose(),V.dispose(),$e.dispose(),Oe.dispose(),u.dispose(),N.dispose(),x.dispose(),ve.dispose(),Ee.dispose(),U.dispose(),Se.dispose(),Se.removeEventListener("sessionstart",Ba),Se.removeEventListener("sessionend",Xi),dr.stop()};function We(L){L.preventDefault(),_c("WebGLRenderer: Context Lost."),O=!0}function nt(){_c("WebGLRenderer: Context Restored."),O=!1;const L=Mt.autoReset,J=oe.enabled,fe=oe.autoUpdate,le=oe.needsUpdate,ce=oe.type;Fe(),Mt.autoReset=L,oe.enabled=J,oe.autoUpdate=fe,oe.needsUpdate=le,oe.type=ce}function Pe(L){wt("WebGLRenderer: A WebGL context could not be created. Reason: ",L.statusMessage)}function lt(L){const J=L.target;J.removeEventListener("dispose",lt),$t(J)}function $t(L){Zn(L),Oe.remove(L)}function Zn(L){const J=Oe.get(L).programs;J!==void 0&&(J.forEach(function(fe){U.releaseProgram(fe)}),L.isShaderMaterial&&U.releaseShaderCache(L))}this.renderBufferDirect=function(L,J,fe,le,ce,Re){J===null&&(J=Yt);const Le=ce.isMesh&&ce.matrixWorld.determinantAffine()<0,Ce=Uo(L,J,fe,le,ce);we.setMaterial(le,Le);let Ie=fe.index,qe=1;if(le.wireframe===!0){if(Ie=x.getWireframeAttribute(fe),Ie===void 0)return;qe=2}const it=fe.drawRange,dt=fe.attributes.position;let Xe=it.start*qe,pt=(it.start+it.count)*qe;Re!==null&&(Xe=Math.max(Xe,Re.start*qe),pt=Math.min(pt,(Re.start+Re.count)*qe)),Ie!==null?(Xe=Math.max(Xe,0),pt=Math.min(pt,Ie.count)):dt!=null&&(Xe=Math.max(Xe,0),pt=Math.min(pt,dt.count));const nn=pt-Xe;if(nn<0||nn===1/0)return;ve.setup(ce,le,Ce,fe,Ie);let Nt,Ut=te;if(Ie!==null&&(Nt=y.get(Ie),Ut=ye,Ut.setIndex(Nt)),ce.isMesh)le.wireframe===!0?(we.setLineWidth(le.wireframeLinewidth*qt()),Ut.setMode(X.LINES)):Ut.setMode(X.TRIANGLES);else if(ce.isLine){let En=le.linewidth;En===void 0&&(En=1),we.setLineWidth(En*qt()),ce.isLineSegments?Ut.setMode(X.LINES):ce.isLineLoop?Ut.setMode(X.LINE_LOOP):Ut.setMode(X.LINE_STRIP)}else ce.isPoints?Ut.setMode(X.POINTS):ce.isSprite&&Ut.setMode(X.TRIANGLES);if(ce.isBatchedMesh)if(Ke.get("WEBGL_multi_draw"))Ut.renderMultiDraw(ce._multiDrawStarts,ce._multiDrawCounts,ce._multiDrawCount);else{const En=ce._multiDrawStarts,Ge=ce._multiDrawCounts,_n=ce._multiDrawCount,_t=Ie?y.get(Ie).bytesPerElement:1,mr=Oe.get(le).currentProgram.getUniforms();for(let vn=0;vn<_n;vn++)mr.setValue(X,"_gl_DrawID",vn),Ut.render(En[vn]/_t,Ge[vn])}else if(ce.isInstancedMesh)Ut.renderInstances(Xe,nn,ce.count);else if(fe.isInstancedBufferGeometry){const En=fe._maxInstanceCount!==void 0?fe._maxInstanceCount:1/0,Ge=Math.min(fe.instanceCount,En);Ut.renderInstances(Xe,nn,Ge)}else Ut.render(Xe,nn)};function Do(L,J,fe,le){W!==null&&L.isNodeMaterial&&W.setObject(le,L),Rt===!0&&q.setState(L,fe,!1),L.transparent===!0&&L.side===Ci&&L.forceSinglePass===!1?(L.side=ui,L.needsUpdate=!0,Yi(L,J,le),L.side=Es,L.needsUpdate=!0,Yi(L,J,le),L.side=Ci):Yi(L,J,le)}this.compile=function(L,J,fe=null){fe===null&&(fe=L),W!==null&&W.renderStart(L,J,fe),R=V.get(fe),R.init(J),A.push(R),fe.traverseVisible(function(ce){ce.isLight&&ce.layers.test(J.layers)&&(R.pushLight(ce),ce.castShadow&&R.pushShadow(ce))}),L!==fe&&L.traverseVisible(function(ce){ce.isLight&&ce.layers.test(J.layers)&&(R.pushLight(ce),ce.castShadow&&R.pushShadow(ce))}),R.setupLights(),W!==null&&W.updateLights(R.state.lightsArray),It=this.localClippingEnabled,Rt=q.init(this.clippingPlanes,It),Rt===!0&&q.setGlobalState(this.clippingPlanes,J),W!==null&&oe.render(R.state.shadowsArray,fe,J);const le=new Set;return L.traverse(function(ce){if(!(ce.isMesh||ce.isPoints||ce.isLine||ce.isSprite))return;const Re=ce.material;if(Re)if(Array.isArray(Re))for(let Le=0;Le<Re.length;Le++){const Ce=Re[Le];Do(Ce,fe,J,ce),le.add(Ce)}else Do(Re,fe,J,ce),le.add(Re)}),R=A.pop(),W!==null&&W.renderEnd(),le},this.compileAsync=function(L,J,fe=null){const le=this.compile(L,J,fe);return new Promise(ce=>{function Re(){if(le.forEach(function(Le){const Ie=Oe.get(Le).currentProgram;(Ie===void 0||Ie.isReady())&&le.delete(Le)}),le.size===0){ce(L);return}setTimeout(Re,10)}Ke.get("KHR_parallel_shader_compile")!==null?Re():setTimeout(Re,10)})};let Ps=null;function Fc(L){Ps&&Ps(L)}function Ba(){dr.stop()}function Xi(){dr.start()}const dr=new hv;dr.setAnimationLoop(Fc),typeof self<"u"&&dr.setContext(self),this.setAnimationLoop=function(L){Ps=L,Se.setAnimationLoop(L),L===null?dr.stop():dr.start()},Se.addEventListener("sessionstart",Ba),Se.addEventListener("sessionend",Xi),this.render=function(L,J){if(J!==void 0&&J.isCamera!==!0){wt("WebGLRenderer.render: camera is not an instance of THREE.Camera.");return}if(O===!0)return;W!==null&&W.renderStart(L,J);const fe=Se.enabled===!0&&Se.isPresenting===!0,le=B!==null&&(re===null||fe)&&B.begin(D,re);if(L.matrixWorldAutoUpdate===!0&&L.updateMatrixWorld(),J.parent===null&&J.matrixWorldAutoUpdate===!0&&J.updateMatrixWorld(),Se.enabled===!0&&Se.isPresenting===!0&&(B===null||B.isCompositing()===!1)&&(Se.cameraAutoUpdate===!0&&Se.updateCamera(J),J=Se.getCamera()),L.isScene===!0&&L.onBeforeRender(D,L,J,re),R=V.get(L,A.length),R.init(J),R.state.textureUnits=$e.getTextureUnits(),A.push(R),bt.multiplyMatrices(J.projectionMatrix,J.matrixWorldInverse),J.isArrayCamera?Tt.setFromArrayCamera(J):Je.setFromProjectionMatrix(bt,Wi,J.reversedDepth),It=this.localClippingEnabled,Rt=q.init(this.clippingPlanes,It),C=Z.get(L,v.length),C.init(),v.push(C),this.info.render.frame++,Se.enabled===!0&&Se.isPresenting===!0){const Le=D.xr.getDepthSensingMesh();Le!==null&&pr(Le,J,-1/0,D.sortObjects)}pr(L,J,0,D.sortObjects),C.finish(),W!==null&&W.updateLights(R.state.lightsArray),D.sortObjects===!0&&C.sort(ze,tt),Bt=Se.enabled===!1||Se.isPresenting===!1||Se.hasDepthSensing()===!1,Bt&&I.addToRenderList(C,L),this.info.autoReset===!0&&this.info.reset(),Rt===!0&&q.beginShadows();const ce=R.state.shadowsArray;if(oe.render(ce,L,J),Rt===!0&&q.endShadows(),(le&&B.hasRenderPass())===!1){const Le=C.opaque,Ce=C.transmissive;if(R.setupLights(),J.isArrayCamera){const Ie=J.cameras;if(Ce.length>0)for(let qe=0,it=Ie.length;qe<it;qe++){const dt=Ie[qe];Ii(Le,Ce,L,dt)}Bt&&I.render(L);for(let qe=0,it=Ie.length;qe<it;qe++){const dt=Ie[qe];Io(C,L,dt,dt.viewport)}}else Ce.length>0&&Ii(Le,Ce,L,J),Bt&&I.render(L),Io(C,L,J)}re!==null&&$===0&&($e.updateMultisampleRenderTarget(re),$e.updateRenderTargetMipmap(re)),le&&B.end(D),L.isScene===!0&&L.onAfterRender(D,L,J),ve.resetDefaultState(),ne=-1,K=null,A.pop(),A.length>0?(R=A[A.length-1],$e.setTextureUnits(R.state.textureUnits),Rt===!0&&q.setGlobalState(D.clippingPlanes,R.state.camera)):R=null,v.pop(),v.length>0?C=v[v.length-1]:C=null,W!==null&&W.renderEnd()};function pr(L,J,fe,le){if(L.visible===!1)return;if(L.layers.test(J.layers)){if(L.isGroup)fe=L.renderOrder;else if(L.isLOD)L.autoUpdate===!0&&L.update(J);else if(L.isLight)R.pushLight(L),L.castShadow&&R.pushShadow(L);else if(L.isSprite){const Le=J.isArrayCamera?Tt:Je;if(!L.frustumCulled||L.intersectsFrustum(Le)){le&&ht.setFromMatrixPosition(L.matrixWorld).applyMatrix4(bt);const Ce=N.update(L),Ie=L.material;Ie.visible&&C.push(L,Ce,Ie,fe,ht.z,null,J)}}else if(L.isMesh||L.isLine||L.isPoints){const Le=J.isArrayCamera?Tt:Je;if(!L.frustumCulled||L.intersectsFrustum(Le)){const Ce=N.update(L),Ie=L.material;if(le&&(L.boundingSphere!==void 0?(L.boundingSphere===null&&L.computeBoundingSphere(),ht.copy(L.boundingSphere.center)):(Ce.boundingSphere===null&&Ce.computeBoundingSphere(),ht.copy(Ce.boundingSphere.center)),ht.applyMatrix4(L.matrixWorld).applyMatrix4(bt)),Array.isArray(Ie)){const qe=Ce.groups;for(let it=0,dt=qe.length;it<dt;it++){const Xe=qe[it],pt=Ie[Xe.materialIndex];pt&&pt.visible&&C.push(L,Ce,pt,fe,ht.z,Xe,J)}}else Ie.visible&&C.push(L,Ce,Ie,fe,ht.z,null,J)}}}const Re=L.children;for(let Le=0,Ce=Re.length;Le<Ce;Le++)pr(Re[Le],J,fe,le)}function Io(L,J,fe,le){const{opaque:ce,transmissive:Re,transparent:Le}=L;R.setupLightsView(fe),Rt===!0&&q.setGlobalState(D.clippingPlanes,fe),le&&we.viewport(se.copy(le)),ce.length>0&&ln(ce,J,fe),Re.length>0&&ln(Re,J,fe),Le.length>0&&ln(Le,J,fe),we.buffers.depth.setTest(!0),we.buffers.depth.setMask(!0),we.buffers.color.setMask(!0),we.setPolygonOffset(!1)}function Ii(L,J,fe,le){if((fe.isScene===!0?fe.overrideMaterial:null)!==null)return;if(R.state.transmissionRenderTarget[le.id]===void 0){const Xe=Ke.has("EXT_color_buffer_half_float")||Ke.has("EXT_color_buffer_float");R.state.transmissionRenderTarget[le.id]=new ar(1,1,{generateMipmaps:!0,type:Xe?ur:xi,minFilter:Jr,samples:Math.max(4,je.samples),stencilBuffer:s,resolveDepthBuffer:!1,resolveStencilBuffer:!1,storeMultisampledDepthBuffer:!1,storeMultisampledStencilBuffer:!1,colorSpace:yt.workingColorSpace})}const Re=R.state.transmissionRenderTarget[le.id],Le=le.viewport||se;Re.setSize(Le.z*D.transmissionResolutionScale,Le.w*D.transmissionResolutionScale);const Ce=D.getRenderTarget(),Ie=D.getActiveCubeFace(),qe=D.getActiveMipmapLevel();D.setRenderTarget(Re),D.getClearColor(ae),_e=D.getClearAlpha(),_e<1&&D.setClearColor(16777215,.5),D.clear(),Bt&&I.render(fe);const it=D.toneMapping;D.toneMapping=Rr;const dt=le.viewport;if(le.viewport!==void 0&&(le.viewport=void 0),R.setupLightsView(le),Rt===!0&&q.setGlobalState(D.clippingPlanes,le),ln(L,fe,le),$e.updateMultisampleRenderTarget(Re),$e.updateRenderTargetMipmap(Re),Ke.has("WEBGL_multisampled_render_to_texture")===!1){let Xe=!1;for(let pt=0,nn=J.length;pt<nn;pt++){const Nt=J[pt],{object:Ut,geometry:En,material:Ge,group:_n}=Nt;if(Ge.side===Ci&&Ut.layers.test(le.layers)){const _t=Ge.side;Ge.side=ui,Ge.needsUpdate=!0,dn(Ut,fe,le,En,Ge,_n),Ge.side=_t,Ge.needsUpdate=!0,Xe=!0}}Xe===!0&&($e.updateMultisampleRenderTarget(Re),$e.updateRenderTargetMipmap(Re))}D.setRenderTarget(Ce,Ie,qe),D.setClearColor(ae,_e),dt!==void 0&&(le.viewport=dt),D.toneMapping=it}function ln(L,J,fe){const le=J.isScene===!0?J.overrideMaterial:null;for(let ce=0,Re=L.length;ce<Re;ce++){const Le=L[ce],{object:Ce,geometry:Ie,group:qe}=Le;let it=Le.material;it.allowOverride===!0&&le!==null&&(it=le),Ce.layers.test(fe.layers)&&dn(Ce,J,fe,Ie,it,qe)}}function dn(L,J,fe,le,ce,Re){W!==null&&ce.isNodeMaterial&&W.setObject(L,ce),L.onBeforeRender(D,J,fe,le,ce,Re),L.modelViewMatrix.multiplyMatrices(fe.matrixWorldInverse,L.matrixWorld),L.normalMatrix.getNormalMatrix(L.modelViewMatrix),ce.onBeforeRender(D,J,fe,le,L,Re),ce.transparent===!0&&ce.side===Ci&&ce.forceSinglePass===!1?(ce.side=ui,ce.needsUpdate=!0,D.renderBufferDirect(fe,J,le,ce,L,Re),ce.side=Es,ce.needsUpdate=!0,D.renderBufferDirect(fe,J,le,ce,L,Re),ce.side=Ci):D.renderBufferDirect(fe,J,le,ce,L,Re),L.onAfterRender(D,J,fe,le,ce,Re)}function pn(L){let J=0;for(const fe of L)fe.texture!==null&&J++;return J}function Yi(L,J,fe){J.isScene!==!0&&(J=Yt);const le=Oe.get(L),ce=R.state.lights,Re=R.state.shadowsArray,Le=ce.state.version,Ce=U.getParameters(L,ce.state,Re,J,fe,R.state.lightProbeGridArray),Ie=U.getProgramCacheKey(Ce);let qe=le.programs;le.environment=L.isMeshStandardMaterial||L.isMeshLambertMaterial||L.isMeshPhongMaterial?J.environment:null,le.fog=J.fog;const it=L.isMeshStandardMaterial||L.isMeshLambertMaterial&&!L.envMap||L.isMeshPhongMaterial&&!L.envMap;le.envMap=u.get(L.envMap||le.environment,it),le.envMapRotation=le.environment!==null&&L.envMap===null?J.environmentRotation:L.envMapRotation,qe===void 0&&(L.addEventListener("dispose",lt),qe=new Map,le.programs=qe,le.programVariants=new Map);let dt=qe.get(Ie);if(dt!==void 0){if(le.currentProgram===dt&&le.lightsStateVersion===Le)return No(L,Ce),dt}else Ce.uniforms=U.getUniforms(L),W!==null&&L.isNodeMaterial&&W.build(L,fe,Ce),L.onBeforeCompile(Ce,D),dt=U.acquireProgram(Ce,Ie),qe.set(Ie,dt),le.uniforms=Ce.uniforms;const Xe=le.uniforms;return(!L.isShaderMaterial&&!L.isRawShaderMaterial||L.clipping===!0)&&(Xe.clippingPlanes=q.uniform),No(L,Ce),le.needsLights=Nr(L),le.lightsStateVersion=Le,le.needsLights&&(Xe.ambientLightColor.value=ce.state.ambient,Xe.lightProbe.value=ce.state.probe,Xe.sunLights.value=ce.state.sun,Xe.sunLightShadows.value=ce.state.sunShadow,Xe.directionalLights.value=ce.state.directional,Xe.directionalLightShadows.value=ce.state.directionalShadow,Xe.spotLights.value=ce.state.spot,Xe.spotLightShadows.value=ce.state.spotShadow,Xe.rectAreaLights.value=ce.state.rectArea,Xe.ltc_1.value=ce.state.rectAreaLTC1,Xe.ltc_2.value=ce.state.rectAreaLTC2,Xe.pointLights.value=ce.state.point,Xe.pointLightShadows.value=ce.state.pointShadow,Xe.hemisphereLights.value=ce.state.hemi,Xe.sunShadowMatrix.value=ce.state.sunShadowMatrix,Xe.sunShadowCascade.value=ce.state.sunShadowCascade,Xe.directionalShadowMatrix.value=ce.state.directionalShadowMatrix,Xe.spotLightMatrix.value=ce.state.spotLightMatrix,Xe.spotLightMap.value=ce.state.spotLightMap,Xe.pointShadowMatrix.value=ce.state.pointShadowMatrix),le.numLightProbeGrids=pn(R.state.lightProbeGridArray),le.currentProgram=dt,le.uniformsList=null,dt}function hi(L,J,fe,le,ce){const Re=Oe.get(L),Le=Re.currentProgram.id+","+le+","+ce;let Ce=Re.programVariants.get(Le);return Ce===void 0?(Ce=Yi(L,J,fe),Re.programVariants.set(Le,Ce)):(Re.currentProgram=Ce,Re.uniformsList=null,Re.outputColorSpace=le,Re.toneMapping=ce),Ce}function Ir(L){if(L.uniformsList===null){const J=L.currentProgram.getUniforms();L.uniformsList=jl.seqWithValue(J.seq,L.uniforms)}return L.uniformsList}function No(L,J){const fe=Oe.get(L);fe.outputColorSpace=J.outputColorSpace,fe.batching=J.batching,fe.batchingColor=J.batchingColor,fe.instancing=J.instancing,fe.instancingColor=J.instancingColor,fe.instancingMorph=J.instancingMorph,fe.skinning=J.skinning,fe.morphTargets=J.morphTargets,fe.morphNormals=J.morphNormals,fe.morphColors=J.morphColors,fe.morphTargetsCount=J.morphTargetsCount,fe.numClippingPlanes=J.numClippingPlanes,fe.numIntersection=J.numClipIntersection,fe.vertexAlphas=J.vertexAlphas,fe.vertexTangents=J.vertexTangents,fe.toneMapping=J.toneMapping}function Uo(L,J,fe,le,ce){J.isScene!==!0&&(J=Yt),$e.resetTextureUnits();const Re=J.fog,Le=le.isMeshStandardMaterial||le.isMeshLambertMaterial||le.isMeshPhongMaterial?J.environment:null,Ce=re===null?D.outputColorSpace:re.isXRRenderTarget===!0?re.texture.colorSpace:yt.workingColorSpace,Ie=le.isMeshStandardMaterial||le.isMeshLambertMaterial&&!le.envMap||le.isMeshPhongMaterial&&!le.envMap,qe=u.get(le.envMap||Le,Ie),it=le.vertexColors===!0&&!!fe.attributes.color&&fe.attributes.color.itemSize===4,dt=!!fe.attributes.tangent&&(!!le.normalMap||le.anisotropy>0),Xe=!!fe.morphAttributes.position,pt=!!fe.morphAttributes.normal,nn=!!fe.morphAttributes.color;let Nt=Rr;le.toneMapped&&(re===null||re.isXRRenderTarget===!0)&&(Nt=D.toneMapping);const Ut=fe.morphAttributes.position||fe.morphAttributes.normal||fe.morphAttributes.color,En=Ut!==void 0?Ut.length:0,Ge=Oe.get(le),_n=R.state.lights;if(Rt===!0&&(It===!0||L!==K)){const Ot=L===K&&le.id===ne;q.setState(le,L,Ot)}let _t=!1,mr=!1;le.version===Ge.__version?Ge.needsLights&&Ge.lightsStateVersion!==_n.state.version||ce.isBatchedMesh&&Ge.batching===!1||!ce.isBatchedMesh&&Ge.batching===!0||ce.isBatchedMesh&&Ge.batchingColor===!0&&ce._colorsTexture===null||ce.isBatchedMesh&&Ge.batchingColor===!1&&ce._colorsTexture!==null||ce.isInstancedMesh&&Ge.instancing===!1||!ce.isInstancedMesh&&Ge.instancing===!0||ce.isSkinnedMesh&&Ge.skinning===!1||!ce.isSkinnedMesh&&Ge.skinning===!0||ce.isInstancedMesh&&Ge.instancingColor===!0&&ce.instanceColor===null||ce.isInstancedMesh&&Ge.instancingColor===!1&&ce.instanceColor!==null||ce.isInstancedMesh&&Ge.instancingMorph===!0&&ce.morphTexture===null||ce.isInstancedMesh&&Ge.instancingMorph===!1&&ce.morphTexture!==null||Ge.envMap!==qe||le.fog===!0&&Ge.fog!==Re||Ge.numClippingPlanes!==void 0&&(Ge.numClippingPlanes!==q.numPlanes||Ge.numIntersection!==q.numIntersection)||Ge.vertexAlphas!==it||Ge.vertexTangents!==dt||Ge.morphTargets!==Xe||Ge.morphNormals!==pt||Ge.morphColors!==nn||Ge.morphTargetsCount!==En||Ge.numLightProbeGrids!==pn(R.state.lightProbeGridArray)?_t=!0:(Ge.outputColorSpace!==Ce||Ge.toneMapping!==Nt)&&(mr=!0):(_t=!0,Ge.__version=le.version);let vn=Ge.currentProgram;(_t===!0||mr===!0)&&(vn=mr===!0?hi(le,J,ce,Ce,Nt):Yi(le,J,ce),W&&le.isNodeMaterial&&W.onUpdateProgram(le,vn,Ge));let Is=!1,qi=!1,gr=!1;const ct=vn.getUniforms(),cn=Ge.uniforms;if(we.useProgram(vn.program)&&(Is=!0,qi=!0,gr=!0),le.id!==ne&&(ne=le.id,qi=!0),Is||K!==L){we.buffers.depth.getReversed()&&L.reversedDepth!==!0&&(L._reversedDepth=!0,L.updateProjectionMatrix()),ct.setValue(X,"projectionMatrix",L.projectionMatrix),ct.setValue(X,"viewMatrix",L.matrixWorldInverse);const xn=ct.map.cameraPosition;xn!==void 0&&xn.setValue(X,an.setFromMatrixPosition(L.matrixWorld)),je.logarithmicDepthBuffer&&ct.setValue(X,"logDepthBufFC",2/(Math.log(L.far+1)/Math.LN2)),(le.isMeshPhongMaterial||le.isMeshToonMaterial||le.isMeshLambertMaterial||le.isMeshBasicMaterial||le.isMeshStandardMaterial||le.isShaderMaterial)&&ct.setValue(X,"isOrthographic",L.isOrthographicCamera===!0),K!==L&&(K=L,qi=!0,gr=!0)}if(Ge.needsLights&&(_n.state.sunShadowMap.length>0&&ct.setValue(X,"sunShadowMap",_n.state.sunShadowMap,$e),_n.state.directionalShadowMap.length>0&&ct.setValue(X,"directionalShadowMap",_n.state.directionalShadowMap,$e),_n.state.spotShadowMap.length>0&&ct.setValue(X,"spotShadowMap",_n.state.spotShadowMap,$e),_n.state.pointShadowMap.length>0&&ct.setValue(X,"pointShadowMap",_n.state.pointShadowMap,$e)),ce.isSkinnedMesh){ct.setOptional(X,ce,"bindMatrix"),ct.setOptional(X,ce,"bindMatrixInverse");const Ot=ce.skeleton;Ot&&(Ot.boneTexture===null&&Ot.computeBoneTexture(),ct.setValue(X,"boneTexture",Ot.boneTexture,$e))}ce.isBatchedMesh&&(ct.setOptional(X,ce,"batchingTexture"),ct.setValue(X,"batchingTexture",ce._matricesTexture,$e),ct.setOptional(X,ce,"batchingIdTexture"),ct.setValue(X,"batchingIdTexture",ce._indirectTexture,$e),ct.setOptional(X,ce,"batchingColorTexture"),ce._colorsTexture!==null&&ct.setValue(X,"batchingColorTexture",ce._colorsTexture,$e));const Kn=fe.morphAttributes;if((Kn.position!==void 0||Kn.normal!==void 0||Kn.color!==void 0)&&Q.update(ce,fe,vn),(qi||Ge.receiveShadow!==ce.receiveShadow)&&(Ge.receiveShadow=ce.receiveShadow,ct.setValue(X,"receiveShadow",ce.receiveShadow)),(le.isMeshStandardMaterial||le.isMeshLambertMaterial||le.isMeshPhongMaterial)&&le.envMap===null&&J.environment!==null&&(cn.envMapIntensity.value=J.environmentIntensity),cn.dfgLUT!==void 0&&(cn.dfgLUT.value=VT()),qi){if(ct.setValue(X,"toneMappingExposure",D.toneMappingExposure),Ge.needsLights&&Ls(cn,gr),Re&&le.fog===!0&&z.refreshFogUniforms(cn,Re),z.refreshMaterialUniforms(cn,le,Me,me,R.state.transmissionRenderTarget[L.id]),Ge.needsLights&&Ge.numLightProbeGrids>0){const Ot=b;let xn=0;for(const Wn of R.state.lightProbeGridArray)Wn.texture!==null&&(Ot.textures[xn]=Wn.texture,Ot.min[xn]=Wn.boundingBox.min,Ot.max[xn]=Wn.boundingBox.max,Ot.resolution[xn]=Wn.resolution,xn++);for(const Wn in Ot)Ot[Wn].length=xn;cn.probesSH.value=Ot.textures,cn.probesMin.value=Ot.min,cn.probesMax.value=Ot.max,cn.probesResolution.value=Ot.resolution}jl.upload(X,Ir(Ge),cn,$e)}if(le.isShaderMaterial&&le.uniformsNeedUpdate===!0&&(jl.upload(X,Ir(Ge),cn,$e),le.uniformsNeedUpdate=!1),le.isSpriteMaterial&&ct.setValue(X,"center",ce.center),ct.setValue(X,"modelViewMatrix",ce.modelViewMatrix),ct.setValue(X,"normalMatrix",ce.normalMatrix),ct.setValue(X,"modelMatrix",ce.matrixWorld),le.uniformsGroups!==void 0){const Ot=le.uniformsGroups;for(let xn=0,Wn=Ot.length;xn<Wn;xn++){const za=Ot[xn];Ee.update(za,vn),Ee.bind(za,vn)}}return vn}function Ls(L,J){L.ambientLightColor.needsUpdate=J,L.lightProbe.needsUpdate=J,L.sunLights.needsUpdate=J,L.sunLightShadows.needsUpdate=J,L.directionalLights.needsUpdate=J,L.directionalLightShadows.needsUpdate=J,L.pointLights.needsUpdate=J,L.pointLightShadows.needsUpdate=J,L.spotLights.needsUpdate=J,L.spotLightShadows.needsUpdate=J,L.rectAreaLights.needsUpdate=J,L.hemisphereLights.needsUpdate=J}function Nr(L){return L.isMeshLambertMaterial||L.isMeshToonMaterial||L.isMeshPhongMaterial||L.isMeshStandardMaterial||L.isShadowMaterial||L.isShaderMaterial&&L.lights===!0}this.getActiveCubeFace=function(){return ie},this.getActiveMipmapLevel=function(){return $},this.getRenderTarget=function(){return re},this.setRenderTargetTextures=function(L,J,fe){const le=Oe.get(L);le.__autoAllocateDepthBuffer=L.resolveDepthBuffer===!1,le.__autoAllocateDepthBuffer===!1&&(le.__useRenderToTexture=!1),Oe.get(L.texture).__webglTexture=J,Oe.get(L.depthTexture).__webglTexture=le.__autoAllocateDepthBuffer?void 0:fe,le.__hasExternalTextures=!0},this.setRenderTargetFramebuffer=function(L,J){const fe=Oe.get(L);fe.__webglFramebuffer=J,fe.__useDefaultFramebuffer=J===void 0},this.setRenderTarget=function(L,J=0,fe=0){re=L,ie=J,$=fe;let le=null,ce=!1,Re=!1;if(L){const Ce=Oe.get(L);if(Ce.__useDefaultFramebuffer!==void 0){we.bindFramebuffer(X.FRAMEBUFFER,Ce.__webglFramebuffer),se.copy(L.viewport),de.copy(L.scissor),he=L.scissorTest,we.viewport(se),we.scissor(de),we.setScissorTest(he),ne=-1;return}else if(Ce.__webglFramebuffer===void 0)$e.setupRenderTarget(L);else if(Ce.__hasExternalTextures)$e.rebindTextures(L,Oe.get(L.texture).__webglTexture,Oe.get(L.depthTexture).__webglTexture);else if(L.depthBuffer){const it=L.depthTexture;if(Ce.__boundDepthTexture!==it){if(it!==null&&Oe.has(it)&&(L.width!==it.image.width||L.height!==it.image.height))throw new Error("THREE.WebGLRenderer: Attached DepthTexture is initialized to the incorrect size.");$e.setupDepthRenderbuffer(L)}}const Ie=L.texture;(Ie.isData3DTexture||Ie.isDataArrayTexture||Ie.isCompressedArrayTexture)&&(Re=!0);const qe=Oe.get(L).__webglFramebuffer;L.isWebGLCubeRenderTarget?(Array.isArray(qe[J])?le=qe[J][fe]:le=qe[J],ce=!0):L.samples>0&&$e.useMultisampledRTT(L)===!1?le=Oe.get(L).__webglMultisampledFramebuffer:Array.isArray(qe)?le=qe[fe]:le=qe,se.copy(L.viewport),de.copy(L.scissor),he=L.scissorTest}else se.copy(ke).multiplyScalar(Me).floor(),de.copy(rt).multiplyScalar(Me).floor(),he=Ye;if(fe!==0&&(le=j),we.bindFramebuffer(X.FRAMEBUFFER,le)&&we.drawBuffers(L,le),we.viewport(se),we.scissor(de),we.setScissorTest(he),ce){const Ce=Oe.get(L.texture);X.framebufferTexture2D(X.FRAMEBUFFER,X.COLOR_ATTACHMENT0,X.TEXTURE_CUBE_MAP_POSITIVE_X+J,Ce.__webglTexture,fe)}else if(Re){const Ce=J;for(let Ie=0;Ie<L.textures.length;Ie++){const qe=Oe.get(L.textures[Ie]);X.framebufferTextureLayer(X.FRAMEBUFFER,X.COLOR_ATTACHMENT0+Ie,qe.__webglTexture,fe,Ce)}}else if(L!==null&&fe!==0){const Ce=Oe.get(L.texture);X.framebufferTexture2D(X.FRAMEBUFFER,X.COLOR_ATTACHMENT0,X.TEXTURE_2D,Ce.__webglTexture,fe)}ne=-1};function Ds(L){const J=Oe.get(L);return(J.__readFormat!==L.format||J.__readType!==L.type)&&(J.__readFormat=L.format,J.__readType=L.type,J.__formatReadable=je.textureFormatReadable(L.format),J.__typeReadable=je.textureTypeReadable(L.type)),J}this.readRenderTargetPixels=function(L,J,fe,le,ce,Re,Le,Ce=0){if(!(L&&L.isWebGLRenderTarget)){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not THREE.WebGLRenderTarget.");return}let Ie=Oe.get(L).__webglFramebuffer;if(L.isWebGLCubeRenderTarget&&Le!==void 0&&(Ie=Ie[Le],Array.isArray(Ie)&&(Ie=Ie[0])),Ie){we.bindFramebuffer(X.FRAMEBUFFER,Ie);try{const qe=L.textures[Ce],it=qe.format,dt=qe.type;L.textures.length>1&&X.readBuffer(X.COLOR_ATTACHMENT0+Ce);const Xe=Ds(qe);if(Xe.__formatReadable===!1){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not in RGBA or implementation defined format.");return}if(Xe.__typeReadable===!1){wt("WebGLRenderer.readRenderTargetPixels: renderTarget is not in UnsignedByteType or implementation defined type.");return}J>=0&&J<=L.width-le&&fe>=0&&fe<=L.height-ce&&X.readPixels(J,fe,le,ce,pe.convert(it),pe.convert(dt),Re)}finally{const qe=re!==null?Oe.get(re).__webglFramebuffer:null;we.bindFramebuffer(X.FRAMEBUFFER,qe)}}},this.readRenderTargetPixelsAsync=async function(L,J,fe,le,ce,Re,Le,Ce=0){if(!(L&&L.isWebGLRenderTarget))throw new Error("THREE.WebGLRenderer.readRenderTargetPixels: renderTarget is not THREE.WebGLRenderTarget.");let Ie=Oe.get(L).__webglFramebuffer;if(L.isWebGLCubeRenderTarget&&Le!==void 0&&(Ie=Ie[Le],Array.isArray(Ie)&&(Ie=Ie[0])),Ie)if(J>=0&&J<=L.width-le&&fe>=0&&fe<=L.height-ce){we.bindFramebuffer(X.FRAMEBUFFER,Ie);const qe=L.textures[Ce],it=qe.format,dt=qe.type;L.textures.length>1&&X.readBuffer(X.COLOR_ATTACHMENT0+Ce);const Xe=Ds(qe);if(Xe.__formatReadable===!1)throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: renderTarget is not in RGBA or implementation defined format.");if(Xe.__typeReadable===!1)throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: renderTarget is not in UnsignedByteType or implementation defined type.");const pt=X.createBuffer();X.bindBuffer(X.PIXEL_PACK_BUFFER,pt),X.bufferData(X.PIXEL_PACK_BUFFER,Re.byteLength,X.STREAM_READ),X.readPixels(J,fe,le,ce,pe.convert(it),pe.convert(dt),0),X.bindBuffer(X.PIXEL_PACK_BUFFER,null);const nn=re!==null?Oe.get(re).__webglFramebuffer:null;we.bindFramebuffer(X.FRAMEBUFFER,nn);const Nt=X.fenceSync(X.SYNC_GPU_COMMANDS_COMPLETE,0);return X.flush(),await uM(X,Nt,4),X.bindBuffer(X.PIXEL_PACK_BUFFER,pt),X.getBufferSubData(X.PIXEL_PACK_BUFFER,0,Re),X.bindBuffer(X.PIXEL_PACK_BUFFER,null),X.deleteBuffer(pt),X.deleteSync(Nt),Re}else throw new Error("THREE.WebGLRenderer.readRenderTargetPixelsAsync: requested read bounds are out of range.")},this.copyFramebufferToTexture=function(L,J=null,fe=0){const le=Math.pow(2,-fe),ce=Math.floor(L.image.width*le),Re=Math.floor(L.image.height*le),Le=J!==null?J.x:0,Ce=J!==null?J.y:0;$e.setTexture2D(L,0),X.copyTexSubImage2D(X.TEXTURE_2D,fe,0,0,Le,Ce,ce,Re),we.unbindTexture()},this.copyTextureToTexture=function(L,J,fe=null,le=null,ce=0,Re=0){let Le,Ce,Ie,qe,it,dt,Xe,pt,nn;const Nt=L.isCompressedTexture?L.mipmaps[Re]:L.image;if(fe!==null)Le=fe.max.x-fe.min.x,Ce=fe.max.y-fe.min.y,Ie=fe.isBox3?fe.max.z-fe.min.z:1,qe=fe.min.x,it=fe.min.y,dt=fe.isBox3?fe.min.z:0;else{const ct=Math.pow(2,-ce);Le=Math.floor(Nt.width*ct),Ce=Math.floor(Nt.height*ct),L.isDataArrayTexture?Ie=Nt.depth:L.isData3DTexture?Ie=Math.floor(Nt.depth*ct):Ie=1,qe=0,it=0,dt=0}le!==null?(Xe=le.x,pt=le.y,nn=le.z):(Xe=0,pt=0,nn=0);const Ut=pe.convert(J.format),En=pe.convert(J.type);let Ge;J.isData3DTexture?($e.setTexture3D(J,0),Ge=X.TEXTURE_3D):J.isDataArrayTexture||J.isCompressedArrayTexture?($e.setTexture2DArray(J,0),Ge=X.TEXTURE_2D_ARRAY):($e.setTexture2D(J,0),Ge=X.TEXTURE_2D),we.activeTexture(X.TEXTURE0),we.pixelStorei(X.UNPACK_FLIP_Y_WEBGL,J.flipY),we.pixelStorei(X.UNPACK_PREMULTIPLY_ALPHA_WEBGL,J.premultiplyAlpha),we.pixelStorei(X.UNPACK_ALIGNMENT,J.unpackAlignment);const _n=we.getParameter(X.UNPACK_ROW_LENGTH),_t=we.getParameter(X.UNPACK_IMAGE_HEIGHT),mr=we.getParameter(X.UNPACK_SKIP_PIXELS),vn=we.getParameter(X.UNPACK_SKIP_ROWS),Is=we.getParameter(X.UNPACK_SKIP_IMAGES);we.pixelStorei(X.UNPACK_ROW_LENGTH,Nt.width),we.pixelStorei(X.UNPACK_IMAGE_HEIGHT,Nt.height),we.pixelStorei(X.UNPACK_SKIP_PIXELS,qe),we.pixelStorei(X.UNPACK_SKIP_ROWS,it),we.pixelStorei(X.UNPACK_SKIP_IMAGES,dt);const qi=L.isDataArrayTexture||L.isData3DTexture,gr=J.isDataArrayTexture||J.isData3DTexture;if(L.isDepthTexture){const ct=Oe.get(L),cn=Oe.get(J),Kn=Oe.get(ct.__renderTarget),Ot=Oe.get(cn.__renderTarget);we.bindFramebuffer(X.READ_FRAMEBUFFER,Kn.__webglFramebuffer),we.bindFramebuffer(X.DRAW_FRAMEBUFFER,Ot.__webglFramebuffer);for(let xn=0;xn<Ie;xn++)qi&&(X.framebufferTextureLayer(X.READ_FRAMEBUFFER,X.COLOR_ATTACHMENT0,Oe.get(L).__webglTexture,ce,dt+xn),X.framebufferTextureLayer(X.DRAW_FRAMEBUFFER,X.COLOR_ATTACHMENT0,Oe.get(J).__webglTexture,Re,nn+xn)),X.blitFramebuffer(qe,it,qe+Le,it+Ce,Xe,pt,Xe+Le,pt+Ce,X.DEPTH_BUFFER_BIT,X.NEAREST);we.bindFramebuffer(X.READ_FRAMEBUFFER,null),we.bindFramebuffer(X.DRAW_FRAMEBUFFER,null)}else if(ce!==0||L.isRenderTargetTexture||Oe.has(L)){const ct=Oe.get(L),cn=Oe.get(J);we.bindFramebuffer(X.READ_FRAMEBUFFER,F),we.bindFramebuffer(X.DRAW_FRAMEBUFFER,Y);for(let Kn=0;Kn<Ie;Kn++)qi?X.framebufferTextureLayer(X.READ_FRAMEBUFFER,X.COLOR_ATTACHMENT0,ct.__webglTexture,ce,dt+Kn):X.framebufferTexture2D(X.READ_FRAMEBUFFER,X.COLOR_ATTACHMENT0,X.TEXTURE_2D,ct.__webglTexture,ce),gr?X.framebufferTextureLayer(X.DRAW_FRAMEBUFFER,X.COLOR_ATTACHMENT0,cn.__webglTexture,Re,nn+Kn):X.framebufferTexture2D(X.DRAW_FRAMEBUFFER,X.COLOR_ATTACHMENT0,X.TEXTURE_2D,cn.__webglTexture,Re),ce!==0?X.blitFramebuffer(qe,it,qe+Le,it+Ce,Xe,pt,Xe+Le,pt+Ce,X.COLOR_BUFFER_BIT,X.NEAREST):gr?X.copyTexSubImage3D(Ge,Re,Xe,pt,nn+Kn,qe,it,Le,Ce):X.copyTexSubImage2D(Ge,Re,Xe,pt,qe,it,Le,Ce);we.bindFramebuffer(X.READ_FRAMEBUFFER,null),we.bindFramebuffer(X.DRAW_FRAMEBUFFER,null)}else gr?L.isDataTexture||L.isData3DTexture?X.texSubImage3D(Ge,Re,Xe,pt,nn,Le,Ce,Ie,Ut,En,Nt.data):J.isCompressedArrayTexture?X.compressedTexSubImage3D(Ge,Re,Xe,pt,nn,Le,Ce,Ie,Ut,Nt.data):X.texSubImage3D(Ge,Re,Xe,pt,nn,Le,Ce,Ie,Ut,En,Nt):L.isDataTexture?X.texSubImage2D(X.TEXTURE_2D,Re,Xe,pt,Le,Ce,Ut,En,Nt.data):L.isCompressedTexture?X.compressedTexSubImage2D(X.TEXTURE_2D,Re,Xe,pt,Nt.width,Nt.height,Ut,Nt.data):X.texSubImage2D(X.TEXTURE_2D,Re,Xe,pt,Le,Ce,Ut,En,Nt);we.pixelStorei(X.UNPACK_ROW_LENGTH,_n),we.pixelStorei(X.UNPACK_IMAGE_HEIGHT,_t),we.pixelStorei(X.UNPACK_SKIP_PIXELS,mr),we.pixelStorei(X.UNPACK_SKIP_ROWS,vn),we.pixelStorei(X.UNPACK_SKIP_IMAGES,Is),Re===0&&J.generateMipmaps===!0&&J.mipmapsAutoUpdate===!0&&X.generateMipmap(Ge),we.unbindTexture()},this.initRenderTarget=function(L){Oe.get(L).__webglFramebuffer===void 0&&$e.setupRenderTarget(L)},this.initTexture=function(L){L.isCubeTexture?$e.setTextureCube(L,0):L.isData3DTexture?$e.setTexture3D(L,0):L.isDataArrayTexture||L.isCompressedArrayTexture?$e.setTexture2DArray(L,0):$e.setTexture2D(L,0),we.unbindTexture()},this.resetState=function(){ie=0,$=0,re=null,we.reset(),ve.reset()},typeof __THREE_DEVTOOLS__<"u"&&__THREE_DEVTOOLS__.dispatchEvent(new CustomEvent("observe",{detail:this}))}get coordinateSystem(){return Wi}get outputColorSpace(){return this._outputColorSpace}set outputColorSpace(e){this._outputColorSpace=e;const t=this.getContext();t.drawingBufferColorSpace=yt._getDrawingBufferColorSpace(e),t.unpackColorSpace=yt._getUnpackColorSpace()}}const Ug={type:"change"},yd={type:"start"},Mv={type:"end"},Il=new Oa,Og=new br,XT=Math.cos(70*H_.DEG2RAD),wn=new H,si=2*Math.PI,Lt={NONE:-1,ROTATE:0,DOLLY:1,PAN:2,TOUCH_ROTATE:3,TOUCH_PAN:4,TOUCH_DOLLY_PAN:5,TOUCH_DOLLY_ROTATE:6},hh=1e-6;class YT extends uv{constructor(e,t=null){super(e,t),this.state=Lt.NONE,this.target=new H,this.cursor=new H,this.minDistance=0,this.maxDistance=1/0,this.minZoom=0,this.maxZoom=1/0,this.minTargetRadius=0,this.maxTargetRadius=1/0,this.minPolarAngle=0,this.maxPolarAngle=Math.PI,this.minAzimuthAngle=-1/0,this.maxAzimuthAngle=1/0,this.enableDamping=!1,this.dampingFactor=.05,this.enableZoom=!0,this.zoomSpeed=1,this.enableRotate=!0,this.rotateSpeed=1,this.keyRotateSpeed=1,this.enablePan=!0,this.panSpeed=1,this.screenSpacePanning=!0,this.keyPanSpeed=7,this.zoomToCursor=!1,this.autoRotate=!1,this.autoRotateSpeed=2,this.keys={LEFT:"ArrowLeft",UP:"ArrowUp",RIGHT:"ArrowRight",BOTTOM:"ArrowDown"},this.mouseButtons={LEFT:mo.ROTATE,MIDDLE:mo.DOLLY,RIGHT:mo.PAN},this.touches={ONE:co.ROTATE,TWO:co.DOLLY_PAN},this.target0=this.target.clone(),this.position0=this.object.position.clone(),this.zoom0=this.object.zoom,this._cursorStyle="auto",this._domElementKeyEvents=null,this._lastPosition=new H,this._lastQuaternion=new Fn,this._lastTargetPosition=new H,this._quat=new Fn().setFromUnitVectors(e.up,new H(0,1,0)),this._quatInverse=this._quat.clone().invert(),this._spherical=new ug,this._sphericalDelta=new ug,this._scale=1,this._panOffset=new H,this._rotateStart=new Ue,this._rotateEnd=new Ue,this._rotateDelta=new Ue,this._panStart=new Ue,this._panEnd=new Ue,this._panDelta=new Ue,this._dollyStart=new Ue,this._dollyEnd=new Ue,this._dollyDelta=new Ue,this._dollyDirection=new H,this._mouse=new Ue,this._performCursorZoom=!1,this._pointers=[],this._pointerPositions={},this._controlActive=!1,this._onPointerMove=$T.bind(this),this._onPointerDown=qT.bind(this),this._onPointerUp=ZT.bind(this),this._onContextMenu=nR.bind(this),this._onMouseWheel=jT.bind(this),this._onKeyDown=QT.bind(this),this._onTouchStart=eR.bind(this),this._onTouchMove=tR.bind(this),this._onMouseDown=KT.bind(this),this._onMouseMove=JT.bind(this),this._interceptControlDown=iR.bind(this),this._interceptControlUp=rR.bind(this),this.domElement!==null&&this.connect(this.domElement),this.update()}set cursorStyle(e){this._cursorStyle=e,e==="grab"?this.domElement.style.cursor="grab":this.domElement.style.cursor="auto"}get cursorStyle(){return this._cursorStyle}connect(e){super.connect(e),this.domElement.addEventListener("pointerdown",this._onPointerDown),this.domElement.addEventListener("pointercancel",this._onPointerUp),this.domElement.addEventListener("contextmenu",this._onContextMenu),this.domElement.addEventListener("wheel",this._onMouseWheel,{passive:!1}),this.domElement.ownerDocument.addEventListener("keydown",this._interceptControlDown,{passive:!0,capture:!0}),this.domElement.style.touchAction="none"}disconnect(){this.state=Lt.NONE,this.domElement.removeEventListener("pointerdown",this._onPointerDown),this.domElement.ownerDocument.removeEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.removeEventListener("pointerup",this._onPointerUp),this.domElement.removeEventListener("pointercancel",this._onPointerUp),this.domElement.removeEventListener("wheel",this._onMouseWheel),this.domElement.removeEventListener("contextmenu",this._onContextMenu),this.stopListenToKeyEvents(),this.domElement.ownerDocument.removeEventListener("keydown",this._interceptControlDown,{capture:!0}),this.domElement.ownerDocument.removeEventListener("keyup",this._interceptControlUp,{capture:!0}),this._controlActive=!1,this._pointers.length=0,this._pointerPositions={},this.domElement.style.touchAction="",this.domElement.style.cursor="auto"}dispose(){this.disconnect()}getPolarAngle(){return this._spherical.phi}getAzimuthalAngle(){return this._spherical.theta}getDistance(){return this.object.position.distanceTo(this.target)}listenToKeyEvents(e){e.addEventListener("keydown",this._onKeyDown),this._domElementKeyEvents=e}stopListenToKeyEvents(){this._domElementKeyEvents!==null&&(this._domElementKeyEvents.removeEventListener("keydown",this._onKeyDown),this._domElementKeyEvents=null)}saveState(){this.target0.copy(this.target),this.position0.copy(this.object.position),this.zoom0=this.object.zoom}reset(){this.target.copy(this.target0),this.object.position.copy(this.position0),this.object.zoom=this.zoom0,this.object.updateProjectionMatrix(),this.dispatchEvent(Ug),this.update(),this.state=Lt.NONE}pan(e,t){this._pan(e,t),this.update()}dollyIn(e){this._dollyIn(e),this.update()}dollyOut(e){this._dollyOut(e),this.update()}rotateLeft(e){this._rotateLeft(e),this.update()}rotateUp(e){this._rotateUp(e),this.update()}update(e=null){const t=this.object.position;wn.copy(t).sub(this.target),wn.applyQuaternion(this._quat),this._spherical.setFromVector3(wn),this.autoRotate&&this.state===Lt.NONE&&this._rotateLeft(this._getAutoRotationAngle(e)),this.enableDamping?(this._spherical.theta+=this._sphericalDelta.theta*this.dampingFactor,this._spherical.phi+=this._sphericalDelta.phi*this.dampingFactor):(this._spherical.theta+=this._sphericalDelta.theta,this._spherical.phi+=this._sphericalDelta.phi);let n=this.minAzimuthAngle,r=this.maxAzimuthAngle;isFinite(n)&&isFinite(r)&&(n<-Math.PI?n+=si:n>Math.PI&&(n-=si),r<-Math.PI?r+=si:r>Math.PI&&(r-=si),n<=r?this._spherical.theta=Math.max(n,Math.min(r,this._spherical.theta)):this._spherical.theta=this._spherical.theta>(n+r)/2?Math.max(n,this._spherical.theta):Math.min(r,this._spherical.theta)),this._spherical.phi=Math.max(this.minPolarAngle,Math.min(this.maxPolarAngle,this._spherical.phi)),this._spherical.makeSafe(),this.enableDamping===!0?this.target.addScaledVector(this._panOffset,this.dampingFactor):this.target.add(this._panOffset),this.target.sub(this.cursor),this.target.clampLength(this.minTargetRadius,this.maxTargetRadius),this.target.add(this.cursor);let s=!1;if(this.zoomToCursor&&this._performCursorZoom||this.object.isOrthographicCamera)this._spherical.radius=this._clampDistance(this._spherical.radius);else{const o=this._spherical.radius;this._spherical.radius=this._clampDistance(this._spherical.radius*this._scale),s=o!=this._spherical.radius}if(wn.setFromSpherical(this._spherical),wn.applyQuaternion(this._quatInverse),t.copy(this.target).add(wn),this.object.lookAt(this.target),this.enableDamping===!0?(this._sphericalDelta.theta*=1-this.dampingFactor,this._sphericalDelta.phi*=1-this.dampingFactor,this._panOffset.multiplyScalar(1-this.dampingFactor)):(this._sphericalDelta.set(0,0,0),this._panOffset.set(0,0,0)),this.zoomToCursor&&this._performCursorZoom){let o=null;if(this.object.isPerspectiveCamera){const a=wn.length();o=this._clampDistance(a*this._scale);const c=a-o;this.object.position.addScaledVector(this._dollyDirection,c),this.object.updateMatrixWorld(),s=!!c}else if(this.object.isOrthographicCamera){const a=new H(this._mouse.x,this._mouse.y,0);a.unproject(this.object);const c=this.object.zoom;this.object.zoom=Math.max(this.minZoom,Math.min(this.maxZoom,this.object.zoom/this._scale)),this.object.updateProjectionMatrix(),s=c!==this.object.zoom;const l=new H(this._mouse.x,this._mouse.y,0);l.unproject(this.object),this.object.position.sub(l).add(a),this.object.updateMatrixWorld(),o=wn.length()}else console.warn("WARNING: OrbitControls.js encountered an unknown camera type - zoom to cursor disabled."),this.zoomToCursor=!1;o!==null&&(this.screenSpacePanning?this.target.set(0,0,-1).transformDirection(this.object.matrix).multiplyScalar(o).add(this.object.position):(Il.origin.copy(this.object.position),Il.direction.set(0,0,-1).transformDirection(this.object.matrix),Math.abs(this.object.up.dot(Il.direction))<XT?this.object.lookAt(this.target):(Og.setFromNormalAndCoplanarPoint(this.object.up,this.target),Il.intersectPlane(Og,this.target))))}else if(this.object.isOrthographicCamera){const o=this.object.zoom;this.object.zoom=Math.max(this.minZoom,Math.min(this.maxZoom,this.object.zoom/this._scale)),o!==this.object.zoom&&(this.object.updateProjectionMatrix(),s=!0)}return this._scale=1,this._performCursorZoom=!1,s||this._lastPosition.distanceToSquared(this.object.position)>hh||8*(1-this._lastQuaternion.dot(this.object.quaternion))>hh||this._lastTargetPosition.distanceToSquared(this.target)>hh?(this.dispatchEvent(Ug),this._lastPosition.copy(this.object.position),this._lastQuaternion.copy(this.object.quaternion),this._lastTargetPosition.copy(this.target),!0):!1}_getAutoRotationAngle(e){return e!==null?si/60*this.autoRotateSpeed*e:si/60/60*this.autoRotateSpeed}_getZoomScale(e){const t=Math.abs(e*.01);return Math.pow(.95,this.zoomSpeed*t)}_rotateLeft(e){this._sphericalDelta.theta-=e}_rotateUp(e){this._sphericalDelta.phi-=e}_panLeft(e,t){wn.setFromMatrixColumn(t,0),wn.multiplyScalar(-e),this._panOffset.add(wn)}_panUp(e,t){this.screenSpacePanning===!0?wn.setFromMatrixColumn(t,1):(wn.setFromMatrixColumn(t,0),wn.crossVectors(this.object.up,wn)),wn.multiplyScalar(e),this._panOffset.add(wn)}_pan(e,t){const n=this.domElement;if(this.object.isPerspectiveCamera){const r=this.object.position;wn.copy(r).sub(this.target);let s=wn.length();s*=Math.tan(this.object.fov/2*Math.PI/180),this._panLeft(2*e*s/n.clientHeight,this.object.matrix),this._panUp(2*t*s/n.clientHeight,this.object.matrix)}else this.object.isOrthographicCamera?(this._panLeft(e*(this.object.right-this.object.left)/this.object.zoom/n.clientWidth,this.object.matrix),this._panUp(t*(this.object.top-this.object.bottom)/this.object.zoom/n.clientHeight,this.object.matrix)):(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - pan disabled."),this.enablePan=!1)}_dollyOut(e){this.object.isPerspectiveCamera||this.object.isOrthographicCamera?this._scale/=e:(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - dolly/zoom disabled."),this.enableZoom=!1)}_dollyIn(e){this.object.isPerspectiveCamera||this.object.isOrthographicCamera?this._scale*=e:(console.warn("WARNING: OrbitControls.js encountered an unknown camera type - dolly/zoom disabled."),this.enableZoom=!1)}_updateZoomParameters(e,t){if(!this.zoomToCursor)return;this._performCursorZoom=!0;const n=this.domElement.getBoundingClientRect(),r=e-n.left,s=t-n.top,o=n.width,a=n.height;this._mouse.x=r/o*2-1,this._mouse.y=-(s/a)*2+1,this._dollyDirection.set(this._mouse.x,this._mouse.y,1).unproject(this.object).sub(this.object.position).normalize()}_clampDistance(e){return Math.max(this.minDistance,Math.min(this.maxDistance,e))}_handleMouseDownRotate(e){this._rotateStart.set(e.clientX,e.clientY)}_handleMouseDownDolly(e){this._updateZoomParameters(e.clientX,e.clientY),this._dollyStart.set(e.clientX,e.clientY)}_handleMouseDownPan(e){this._panStart.set(e.clientX,e.clientY)}_handleMouseMoveRotate(e){this._rotateEnd.set(e.clientX,e.clientY),this._rotateDelta.subVectors(this._rotateEnd,this._rotateStart).multiplyScalar(this.rotateSpeed);const t=this.domElement;this._rotateLeft(si*this._rotateDelta.x/t.clientHeight),this._rotateUp(si*this._rotateDelta.y/t.clientHeight),this._rotateStart.copy(this._rotateEnd),this.update()}_handleMouseMoveDolly(e){this._dollyEnd.set(e.clientX,e.clientY),this._dollyDelta.subVectors(this._dollyEnd,this._dollyStart),this._dollyDelta.y>0?this._dollyOut(this._getZoomScale(this._dollyDelta.y)):this._dollyDelta.y<0&&this._dollyIn(this._getZoomScale(this._dollyDelta.y)),this._dollyStart.copy(this._dollyEnd),this.zoomToCursor&&(this._performCursorZoom=!0,this._dollyDirection.set(this._mouse.x,this._mouse.y,1).unproject(this.object).sub(this.object.position).normalize()),this.update()}_handleMouseMovePan(e){this._panEnd.set(e.clientX,e.clientY),this._panDelta.subVectors(this._panEnd,this._panStart).multiplyScalar(this.panSpeed),this._pan(this._panDelta.x,this._panDelta.y),this._panStart.copy(this._panEnd),this.update()}_handleMouseWheel(e){this._updateZoomParameters(e.clientX,e.clientY),e.deltaY<0?this._dollyIn(this._getZoomScale(e.deltaY)):e.deltaY>0&&this._dollyOut(this._getZoomScale(e.deltaY)),this.update()}_handleKeyDown(e){let t=!1;switch(e.code){case this.keys.UP:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateUp(si*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(0,this.keyPanSpeed),t=!0;break;case this.keys.BOTTOM:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateUp(-si*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(0,-this.keyPanSpeed),t=!0;break;case this.keys.LEFT:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateLeft(si*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(this.keyPanSpeed,0),t=!0;break;case this.keys.RIGHT:e.ctrlKey||e.metaKey||e.shiftKey?this.enableRotate&&this._rotateLeft(-si*this.keyRotateSpeed/this.domElement.clientHeight):this.enablePan&&this._pan(-this.keyPanSpeed,0),t=!0;break}t&&(e.preventDefault(),this.update())}_handleTouchStartRotate(e){if(this._pointers.length===1)this._rotateStart.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._rotateStart.set(n,r)}}_handleTouchStartPan(e){if(this._pointers.length===1)this._panStart.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._panStart.set(n,r)}}_handleTouchStartDolly(e){const t=this._getSecondPointerPosition(e),n=e.pageX-t.x,r=e.pageY-t.y,s=Math.sqrt(n*n+r*r);this._dollyStart.set(0,s)}_handleTouchStartDollyPan(e){this.enableZoom&&this._handleTouchStartDolly(e),this.enablePan&&this._handleTouchStartPan(e)}_handleTouchStartDollyRotate(e){this.enableZoom&&this._handleTouchStartDolly(e),this.enableRotate&&this._handleTouchStartRotate(e)}_handleTouchMoveRotate(e){if(this._pointers.length==1)this._rotateEnd.set(e.pageX,e.pageY);else{const n=this._getSecondPointerPosition(e),r=.5*(e.pageX+n.x),s=.5*(e.pageY+n.y);this._rotateEnd.set(r,s)}this._rotateDelta.subVectors(this._rotateEnd,this._rotateStart).multiplyScalar(this.rotateSpeed);const t=this.domElement;this._rotateLeft(si*this._rotateDelta.x/t.clientHeight),this._rotateUp(si*this._rotateDelta.y/t.clientHeight),this._rotateStart.copy(this._rotateEnd)}_handleTouchMovePan(e){if(this._pointers.length===1)this._panEnd.set(e.pageX,e.pageY);else{const t=this._getSecondPointerPosition(e),n=.5*(e.pageX+t.x),r=.5*(e.pageY+t.y);this._panEnd.set(n,r)}this._panDelta.subVectors(this._panEnd,this._panStart).multiplyScalar(this.panSpeed),this._pan(this._panDelta.x,this._panDelta.y),this._panStart.copy(this._panEnd)}_handleTouchMoveDolly(e){const t=this._getSecondPointerPosition(e),n=e.pageX-t.x,r=e.pageY-t.y,s=Math.sqrt(n*n+r*r);this._dollyEnd.set(0,s),this._dollyDelta.set(0,Math.pow(this._dollyEnd.y/this._dollyStart.y,this.zoomSpeed)),this._dollyOut(this._dollyDelta.y),this._dollyStart.copy(this._dollyEnd);const o=(e.pageX+t.x)*.5,a=(e.pageY+t.y)*.5;this._updateZoomParameters(o,a)}_handleTouchMoveDollyPan(e){this.enableZoom&&this._handleTouchMoveDolly(e),this.enablePan&&this._handleTouchMovePan(e)}_handleTouchMoveDollyRotate(e){this.enableZoom&&this._handleTouchMoveDolly(e),this.enableRotate&&this._handleTouchMoveRotate(e)}_addPointer(e){this._pointers.push(e.pointerId)}_removePointer(e){delete this._pointerPositions[e.pointerId];for(let t=0;t<this._pointers.length;t++)if(this._pointers[t]==e.pointerId){this._pointers.splice(t,1);return}}_isTrackingPointer(e){for(let t=0;t<this._pointers.length;t++)if(this._pointers[t]==e.pointerId)return!0;return!1}_trackPointer(e){let t=this._pointerPositions[e.pointerId];t===void 0&&(t=new Ue,this._pointerPositions[e.pointerId]=t),t.set(e.pageX,e.pageY)}_getSecondPointerPosition(e){const t=e.pointerId===this._pointers[0]?this._pointers[1]:this._pointers[0];return this._pointerPositions[t]}_customWheelEvent(e){const t=e.deltaMode,n={clientX:e.clientX,clientY:e.clientY,deltaY:e.deltaY};switch(t){case 1:n.deltaY*=16;break;case 2:n.deltaY*=100;break}return e.ctrlKey&&!this._controlActive&&(n.deltaY*=10),n}}function qT(i){this.enabled!==!1&&(this._pointers.length===0&&(this.domElement.setPointerCapture(i.pointerId),this.domElement.ownerDocument.addEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.addEventListener("pointerup",this._onPointerUp)),!this._isTrackingPointer(i)&&(this._addPointer(i),i.pointerType==="touch"?this._onTouchStart(i):this._onMouseDown(i),this._cursorStyle==="grab"&&(this.domElement.style.cursor="grabbing")))}function $T(i){this.enabled!==!1&&(i.pointerType==="touch"?this._onTouchMove(i):this._onMouseMove(i))}function ZT(i){switch(this._removePointer(i),this._pointers.length){case 0:this.domElement.releasePointerCapture(i.pointerId),this.domElement.ownerDocument.removeEventListener("pointermove",this._onPointerMove),this.domElement.ownerDocument.removeEventListener("pointerup",this._onPointerUp),this.dispatchEvent(Mv),this.state=Lt.NONE,this._cursorStyle==="grab"&&(this.domElement.style.cursor="grab");break;case 1:const e=this._pointers[0],t=this._pointerPositions[e];this._onTouchStart({pointerId:e,pageX:t.x,pageY:t.y});break}}function KT(i){let e;switch(i.button){case 0:e=this.mouseButtons.LEFT;break;case 1:e=this.mouseButtons.MIDDLE;break;case 2:e=this.mouseButtons.RIGHT;break;default:e=-1}switch(e){case mo.DOLLY:if(this.enableZoom===!1)return;this._handleMouseDownDolly(i),this.state=Lt.DOLLY;break;case mo.ROTATE:if(i.ctrlKey||i.metaKey||i.shiftKey){if(this.enablePan===!1)return;this._handleMouseDownPan(i),this.state=Lt.PAN}else{if(this.enableRotate===!1)return;this._handleMouseDownRotate(i),this.state=Lt.ROTATE}break;case mo.PAN:if(i.ctrlKey||i.metaKey||i.shiftKey){if(this.enableRotate===!1)return;this._handleMouseDownRotate(i),this.state=Lt.ROTATE}else{if(this.enablePan===!1)return;this._handleMouseDownPan(i),this.state=Lt.PAN}break;default:this.state=Lt.NONE}this.state!==Lt.NONE&&this.dispatchEvent(yd)}function JT(i){switch(this.state){case Lt.ROTATE:if(this.enableRotate===!1)return;this._handleMouseMoveRotate(i);break;case Lt.DOLLY:if(this.enableZoom===!1)return;this._handleMouseMoveDolly(i);break;case Lt.PAN:if(this.enablePan===!1)return;this._handleMouseMovePan(i);break}}function jT(i){this.enabled===!1||this.enableZoom===!1||this.state!==Lt.NONE||(i.preventDefault(),this.dispatchEvent(yd),this._handleMouseWheel(this._customWheelEvent(i)),this.dispatchEvent(Mv))}function QT(i){this.enabled!==!1&&this._handleKeyDown(i)}function eR(i){switch(this._trackPointer(i),this._pointers.length){case 1:switch(this.touches.ONE){case co.ROTATE:if(this.enableRotate===!1){this.state=Lt.NONE;break}this._handleTouchStartRotate(i),this.state=Lt.TOUCH_ROTATE;break;case co.PAN:if(this.enablePan===!1){this.state=Lt.NONE;break}this._handleTouchStartPan(i),this.state=Lt.TOUCH_PAN;break;default:this.state=Lt.NONE}break;case 2:switch(this.touches.TWO){case co.DOLLY_PAN:if(this.enableZoom===!1&&this.enablePan===!1)return;this._handleTouchStartDollyPan(i),this.state=Lt.TOUCH_DOLLY_PAN;break;case co.DOLLY_ROTATE:if(this.enableZoom===!1&&this.enableRotate===!1)return;this._handleTouchStartDollyRotate(i),this.state=Lt.TOUCH_DOLLY_ROTATE;break;default:this.state=Lt.NONE}break;default:this.state=Lt.NONE}this.state!==Lt.NONE&&this.dispatchEvent(yd)}function tR(i){switch(this._trackPointer(i),this.state){case Lt.TOUCH_ROTATE:if(this.enableRotate===!1)return;this._handleTouchMoveRotate(i),this.update();break;case Lt.TOUCH_PAN:if(this.enablePan===!1)return;this._handleTouchMovePan(i),this.update();break;case Lt.TOUCH_DOLLY_PAN:if(this.enableZoom===!1&&this.enablePan===!1)return;this._handleTouchMoveDollyPan(i),this.update();break;case Lt.TOUCH_DOLLY_ROTATE:if(this.enableZoom===!1&&this.enableRotate===!1)return;this._handleTouchMoveDollyRotate(i),this.update();break;default:this.state=Lt.NONE}}function nR(i){this.enabled!==!1&&i.preventDefault()}function iR(i){i.key==="Control"&&(this._controlActive=!0,this.domElement.ownerDocument.addEventListener("keyup",this._interceptControlUp,{passive:!0,capture:!0}))}function rR(i){i.key==="Control"&&(this._controlActive=!1,this.domElement.ownerDocument.removeEventListener("keyup",this._interceptControlUp,{passive:!0,capture:!0}))}const fs=new Wb,fn=new H,Yr=new H,en=new Fn,Fg={X:new H(1,0,0),Y:new H(0,1,0),Z:new H(0,0,1)},fh={type:"change"},kg={type:"mouseDown",mode:null},Bg={type:"mouseUp",mode:null},zg={type:"objectChange"};class sR extends uv{constructor(e,t=null){super(void 0,t);const n=new hR(this);this._root=n;const r=new fR;this._gizmo=r,n.add(r);const s=new dR;this._plane=s,n.add(s);const o=this;function a(S,b){let C=b;Object.defineProperty(o,S,{get:function(){return C!==void 0?C:b},set:function(R){C!==R&&(C=R,s[S]=R,r[S]=R,o.dispatchEvent({type:S+"-changed",value:R}),o.dispatchEvent(fh))}}),o[S]=b,s[S]=b,r[S]=b}a("camera",e),a("object",void 0),a("enabled",!0),a("axis",null),a("mode","translate"),a("translationSnap",null),a("rotationSnap",null),a("scaleSnap",null),a("space","world"),a("size",1),this.viewport=null,a("dragging",!1),a("showX",!0),a("showY",!0),a("showZ",!0),a("showXY",!0),a("showYZ",!0),a("showXZ",!0),a("showXYZE",!0),a("showE",!0),a("minX",-1/0),a("maxX",1/0),a("minY",-1/0),a("maxY",1/0),a("minZ",-1/0),a("maxZ",1/0);const c=new H,l=new H,h=new Fn,d=new Fn,f=new H,p=new Fn,m=new H,E=new H,g=new H,_=0,M=new H;a("worldPosition",c),a("worldPositionStart",l),a("worldQuaternion",h),a("worldQuaternionStart",d),a("cameraPosition",f),a("cameraQuaternion",p),a("pointStart",m),a("pointEnd",E),a("rotationAxis",g),a("rotationAngle",_),a("eye",M),this._offset=new H,this._startNorm=new H,this._endNorm=new H,this._cameraScale=new H,this._parentPosition=new H,this._parentQuaternion=new Fn,this._parentQuaternionInv=new Fn,this._parentScale=new H,this._worldScaleStart=new H,this._worldQuaternionInv=new Fn,this._worldScale=new H,this._positionStart=new H,this._quaternionStart=new Fn,this._scaleStart=new H,this._getPointer=oR.bind(this),this._onPointerDown=lR.bind(this),this._onPointerHover=aR.bind(this),this._onPointerMove=cR.bind(this),this._onPointerUp=uR.bind(this),t!==null&&this.connect(t)}connect(e){super.connect(e),this.domElement.addEventListener("pointerdown",this._onPointerDown),this.domElement.addEventListener("pointermove",this._onPointerHover),this.domElement.addEventListener("pointerup",this._onPointerUp),this.domElement.style.touchAction="none"}disconnect(){this.domElement.removeEventListener("pointerdown",this._onPointerDown),this.domElement.removeEventListener("pointermove",this._onPointerHover),this.domElement.removeEventListener("pointermove",this._onPointerMove),this.domElement.removeEventListener("pointerup",this._onPointerUp),this.domElement.style.touchAction=""}getHelper(){return this._root}pointerHover(e){if(this.object===void 0||this.dragging===!0)return;e!==null&&fs.setFromCamera(e,this.camera);const t=dh(this._gizmo.picker[this.mode],fs);t?this.axis=t.object.name:this.axis=null}pointerDown(e){if(!(this.object===void 0||this.dragging===!0||e!=null&&e.button!==0)&&this.axis!==null){e!==null&&fs.setFromCamera(e,this.camera);const t=dh(this._plane,fs,!0);t&&(this.object.updateMatrixWorld(),this.object.parent.updateMatrixWorld(),this._positionStart.copy(this.object.position),this._quaternionStart.copy(this.object.quaternion),this._scaleStart.copy(this.object.scale),this.object.matrixWorld.decompose(this.worldPositionStart,this.worldQuaternionStart,this._worldScaleStart),this.pointStart.copy(t.point).sub(this.worldPositionStart)),this.dragging=!0,kg.mode=this.mode,this.dispatchEvent(kg)}}pointerMove(e){const t=this.axis,n=this.mode,r=this.object;let s=this.space;if(n==="scale"?s="local":(t==="E"||t==="XYZE"||t==="XYZ")&&(s="world"),r===void 0||t===null||this.dragging===!1||e!==null&&e.button!==-1)return;e!==null&&fs.setFromCamera(e,this.camera);const o=dh(this._plane,fs,!0);if(o){if(this.pointEnd.copy(o.point).sub(this.worldPositionStart),n==="translate")this._offset.copy(this.pointEnd).sub(this.pointStart),s==="local"&&t!=="XYZ"&&this._offset.applyQuaternion(this._worldQuaternionInv),t.indexOf("X")===-1&&(this._offset.x=0),t.indexOf("Y")===-1&&(this._offset.y=0),t.indexOf("Z")===-1&&(this._offset.z=0),s==="local"&&t!=="XYZ"?this._offset.applyQuaternion(this._quaternionStart).divide(this._parentScale):this._offset.applyQuaternion(this._parentQuaternionInv).divide(this._parentScale),r.position.copy(this._offset).add(this._positionStart),this.translationSnap&&(s==="local"&&(r.position.applyQuaternion(en.copy(this._quaternionStart).invert()),t.search("X")!==-1&&(r.position.x=Math.round(r.position.x/this.translationSnap)*this.translationSnap),t.search("Y")!==-1&&(r.position.y=Math.round(r.position.y/this.translationSnap)*this.translationSnap),t.search("Z")!==-1&&(r.position.z=Math.round(r.position.z/this.translationSnap)*this.translationSnap),r.position.applyQuaternion(this._quaternionStart)),s==="world"&&(r.getWorldPosition(fn),t.search("X")!==-1&&(fn.x=Math.round(fn.x/this.translationSnap)*this.translationSnap),t.search("Y")!==-1&&(fn.y=Math.round(fn.y/this.translationSnap)*this.translationSnap),t.search("Z")!==-1&&(fn.z=Math.round(fn.z/this.translationSnap)*this.translationSnap),r.position.copy(r.parent.worldToLocal(fn)))),r.position.x=Math.max(this.minX,Math.min(this.maxX,r.position.x)),r.position.y=Math.max(this.minY,Math.min(this.maxY,r.position.y)),r.position.z=Math.max(this.minZ,Math.min(this.maxZ,r.position.z));else if(n==="scale"){if(t.search("XYZ")!==-1){let a=this.pointEnd.length()/this.pointStart.length();this.pointEnd.dot(this.pointStart)<0&&(a*=-1),Yr.set(a,a,a)}else fn.copy(this.pointStart),Yr.copy(this.pointEnd),fn.applyQuaternion(this._worldQuaternionInv),Yr.applyQuaternion(this._worldQuaternionInv),Yr.divide(fn),t.search("X")===-1&&(Yr.x=1),t.search("Y")===-1&&(Yr.y=1),t.search("Z")===-1&&(Yr.z=1);r.scale.copy(this._scaleStart).multiply(Yr),this.scaleSnap&&(t.search("X")!==-1&&(r.scale.x=Math.round(r.scale.x/this.scaleSnap)*this.scaleSnap||this.scaleSnap),t.search("Y")!==-1&&(r.scale.y=Math.round(r.scale.y/this.scaleSnap)*this.scaleSnap||this.scaleSnap),t.search("Z")!==-1&&(r.scale.z=Math.round(r.scale.z/this.scaleSnap)*this.scaleSnap||this.scaleSnap))}else if(n==="rotate"){this._offset.copy(this.pointEnd).sub(this.pointStart);const a=20/this.worldPosition.distanceTo(fn.setFromMatrixPosition(this.camera.matrixWorld));let c=!1;t==="XYZE"?(this.rotationAxis.copy(this._offset).cross(this.eye).normalize(),this.rotationAngle=this._offset.dot(fn.copy(this.rotationAxis).cross(this.eye))*a):(t==="X"||t==="Y"||t==="Z")&&(this.rotationAxis.copy(Fg[t]),fn.copy(Fg[t]),s==="local"&&fn.applyQuaternion(this.worldQuaternion),fn.cross(this.eye),fn.length()===0?c=!0:this.rotationAngle=this._offset.dot(fn.normalize())*a),(t==="E"||c)&&(this.rotationAxis.copy(this.eye),this.rotationAngle=this.pointEnd.angleTo(this.pointStart),this._startNorm.copy(this.pointStart).normalize(),this._endNorm.copy(this.pointEnd).normalize(),this.rotationAngle*=this._endNorm.cross(this._startNorm).dot(this.eye)<0?1:-1),this.rotationSnap&&(this.rotationAngle=Math.round(this.rotationAngle/this.rotationSnap)*this.rotationSnap),s==="local"&&t!=="E"&&t!=="XYZE"?(r.quaternion.copy(this._quaternionStart),r.quaternion.multiply(en.setFromAxisAngle(this.rotationAxis,this.rotationAngle)).normalize()):(this.rotationAxis.applyQuaternion(this._parentQuaternionInv),r.quaternion.copy(en.setFromAxisAngle(this.rotationAxis,this.rotationAngle)),r.quaternion.multiply(this._quaternionStart).normalize())}this.dispatchEvent(fh),this.dispatchEvent(zg)}}pointerUp(e){e!==null&&e.button!==0||(this.dragging&&this.axis!==null&&(Bg.mode=this.mode,this.dispatchEvent(Bg)),this.dragging=!1,this.axis=null)}dispose(){this.disconnect(),this._root.dispose()}attach(e){return this.object=e,this._root.visible=!0,this}detach(){return this.object=void 0,this.axis=null,this._root.visible=!1,this}reset(){this.enabled&&this.dragging&&(this.object.position.copy(this._positionStart),this.object.quaternion.copy(this._quaternionStart),this.object.scale.copy(this._scaleStart),this.dispatchEvent(fh),this.dispatchEvent(zg),this.pointStart.copy(this.pointEnd))}getRaycaster(){return fs}getMode(){return this.mode}setMode(e){this.mode=e}setTranslationSnap(e){this.translationSnap=e}setRotationSnap(e){this.rotationSnap=e}setScaleSnap(e){this.scaleSnap=e}setSize(e){this.size=e}setSpace(e){this.space=e}setColors(e,t,n,r){const s=this._gizmo.materialLib;s.xAxis.color.set(e),s.yAxis.color.set(t),s.zAxis.color.set(n),s.active.color.set(r),s.xAxisTransparent.color.set(e),s.yAxisTransparent.color.set(t),s.zAxisTransparent.color.set(n),s.activeTransparent.color.set(r),s.xAxis._color&&s.xAxis._color.set(e),s.yAxis._color&&s.yAxis._color.set(t),s.zAxis._color&&s.zAxis._color.set(n),s.active._color&&s.active._color.set(r),s.xAxisTransparent._color&&s.xAxisTransparent._color.set(e),s.yAxisTransparent._color&&s.yAxisTransparent._color.set(t),s.zAxisTransparent._color&&s.zAxisTransparent._color.set(n),s.activeTransparent._color&&s.activeTransparent._color.set(r)}}function oR(i){if(this.domElement.ownerDocument.pointerLockElement)return{x:0,y:0,button:i.button};{const e=this.domElement.getBoundingClientRect(),t=this.viewport;let n,r,s,o;return t!==null?(n=t.x,r=e.height-t.y-t.w,s=t.z,o=t.w):(n=0,r=0,s=e.width,o=e.height),{x:(i.clientX-e.left-n)/s*2-1,y:-(i.clientY-e.top-r)/o*2+1,button:i.button}}}function aR(i){if(this.enabled)switch(i.pointerType){case"mouse":case"pen":this.pointerHover(this._getPointer(i));break}}function lR(i){this.enabled&&(document.pointerLockElement||this.domElement.setPointerCapture(i.pointerId),this.domElement.addEventListener("pointermove",this._onPointerMove),this.pointerHover(this._getPointer(i)),this.pointerDown(this._getPointer(i)))}function cR(i){this.enabled&&this.pointerMove(this._getPointer(i))}function uR(i){this.enabled&&(this.domElement.releasePointerCapture(i.pointerId),this.domElement.removeEventListener("pointermove",this._onPointerMove),this.pointerUp(this._getPointer(i)))}function dh(i,e,t){const n=e.intersectObject(i,!0);for(let r=0;r<n.length;r++)if(n[r].object.visible||t)return n[r];return!1}const Nl=new Pr,zt=new H(0,1,0),Hg=new H(0,0,0),Gg=new St,Ul=new Fn,Ql=new Fn,tr=new H,Sc=new St,ca=new H(1,0,0),_s=new H(0,1,0),ua=new H(0,0,1),Ol=new H,jo=new H,Qo=new H;class hR extends on{constructor(e){super(),this.isTransformControlsRoot=!0,this.controls=e,this.visible=!1}updateMatrixWorld(e){const t=this.controls;t.object!==void 0&&(t.object.updateMatrixWorld(),t.object.parent===null?console.error("TransformControls: The attached 3D object must be a part of the scene graph."):t.object.parent.matrixWorld.decompose(t._parentPosition,t._parentQuaternion,t._parentScale),t.object.matrixWorld.decompose(t.worldPosition,t.worldQuaternion,t._worldScale),t._parentQuaternionInv.copy(t._parentQuaternion).invert(),t._worldQuaternionInv.copy(t.worldQuaternion).invert()),t.camera.updateMatrixWorld(),t.camera.matrixWorld.decompose(t.cameraPosition,t.cameraQuaternion,t._cameraScale),t.camera.isOrthographicCamera?t.camera.getWorldDirection(t.eye).negate():t.eye.copy(t.cameraPosition).sub(t.worldPosition).normalize(),this.parent&&(Sc.copy(this.parent.matrixWorld).invert(),Sc.decompose(this.position,this.quaternion,this.scale)),super.updateMatrixWorld(e)}dispose(){this.traverse(function(e){e.geometry&&e.geometry.dispose(),e.material&&e.material.dispose()})}}class fR extends on{constructor(){super(),this.isTransformControlsGizmo=!0,this.type="TransformControlsGizmo";const e=new Fa({depthTest:!1,depthWrite:!1,fog:!1,toneMapped:!1,transparent:!0}),t=new rr({depthTest:!1,depthWrite:!1,fog:!1,toneMapped:!1,transparent:!0}),n=e.clone();n.opacity=.15;const r=t.clone();r.opacity=.5;const s=e.clone();s.color.setHex(16711680);const o=e.clone();o.color.setHex(65280);const a=e.clone();a.color.setHex(255);const c=e.clone();c.color.setHex(16711680),c.opacity=.5;const l=e.clone();l.color.setHex(65280),l.opacity=.5;const h=e.clone();h.color.setHex(255),h.opacity=.5;const d=e.clone();d.opacity=.25;const f=e.clone();f.color.setHex(16776960),f.opacity=.25;const p=e.clone();p.color.setHex(16776960);const m=e.clone();m.color.setHex(7895160),this.materialLib={xAxis:s,yAxis:o,zAxis:a,active:p,xAxisTransparent:c,yAxisTransparent:l,zAxisTransparent:h,activeTransparent:f};const E=new Hn(0,.04,.1,12);E.translate(0,.05,0);const g=new rn(.08,.08,.08);g.translate(0,.04,0);const _=new Xt;_.setAttribute("position",new gt([0,0,0,1,0,0],3));const M=new Hn(.0075,.0075,.5,3);M.translate(0,.25,0);function S(Y,ie){const $=new xs(Y,.0075,3,64,ie*Math.PI*2);return $.rotateY(Math.PI/2),$.rotateX(Math.PI/2),$}function b(){const Y=new Xt;return Y.setAttribute("position",new gt([0,0,0,1,1,1],3)),Y}const C={X:[[new Ne(E,s),[.5,0,0],[0,0,-Math.PI/2]],[new Ne(E,s),[-.5,0,0],[0,0,Math.PI/2]],[new Ne(M,s),[0,0,0],[0,0,-Math.PI/2]]],Y:[[new Ne(E,o),[0,.5,0]],[new Ne(E,o),[0,-.5,0],[Math.PI,0,0]],[new Ne(M,o)]],Z:[[new Ne(E,a),[0,0,.5],[Math.PI/2,0,0]],[new Ne(E,a),[0,0,-.5],[-Math.PI/2,0,0]],[new Ne(M,a),null,[Math.PI/2,0,0]]],XYZ:[[new Ne(new ho(.1,0),d),[0,0,0]]],XY:[[new Ne(new rn(.15,.15,.01),h),[.15,.15,0]]],YZ:[[new Ne(new rn(.15,.15,.01),c),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new Ne(new rn(.15,.15,.01),l),[.15,0,.15],[-Math.PI/2,0,0]]]},R={X:[[new Ne(new Hn(.2,0,.6,4),n),[.3,0,0],[0,0,-Math.PI/2]],[new Ne(new Hn(.2,0,.6,4),n),[-.3,0,0],[0,0,Math.PI/2]]],Y:[[new Ne(new Hn(.2,0,.6,4),n),[0,.3,0]],[new Ne(new Hn(.2,0,.6,4),n),[0,-.3,0],[0,0,Math.PI]]],Z:[[new Ne(new Hn(.2,0,.6,4),n),[0,0,.3],[Math.PI/2,0,0]],[new Ne(new Hn(.2,0,.6,4),n),[0,0,-.3],[-Math.PI/2,0,0]]],XYZ:[[new Ne(new ho(.2,0),n)]],XY:[[new Ne(new rn(.2,.2,.01),n),[.15,.15,0]]],YZ:[[new Ne(new rn(.2,.2,.01),n),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new Ne(new rn(.2,.2,.01),n),[.15,0,.15],[-Math.PI/2,0,0]]]},v={START:[[new Ne(new ho(.01,2),r),null,null,null,"helper"]],END:[[new Ne(new ho(.01,2),r),null,null,null,"helper"]],DELTA:[[new Ai(b(),r),null,null,null,"helper"]],X:[[new Ai(_,r),[-1e3,0,0],null,[1e6,1,1],"helper"]],Y:[[new Ai(_,r),[0,-1e3,0],[0,0,Math.PI/2],[1e6,1,1],"helper"]],Z:[[new Ai(_,r),[0,0,-1e3],[0,-Math.PI/2,0],[1e6,1,1],"helper"]]},A={XYZE:[[new Ne(S(.5,1),m),null,[0,Math.PI/2,0]]],X:[[new Ne(S(.5,.5),s)]],Y:[[new Ne(S(.5,.5),o),null,[0,0,-Math.PI/2]]],Z:[[new Ne(S(.5,.5),a),null,[0,Math.PI/2,0]]],E:[[new Ne(S(.75,1),f),null,[0,Math.PI/2,0]]]},B={AXIS:[[new Ai(_,r),[-1e3,0,0],null,[1e6,1,1],"helper"]]},D={XYZE:[[new Ne(new Ia(.25,10,8),n)]],X:[[new Ne(new xs(.5,.1,4,24),n),[0,0,0],[0,-Math.PI/2,-Math.PI/2]]],Y:[[new Ne(new xs(.5,.1,4,24),n),[0,0,0],[Math.PI/2,0,0]]],Z:[[new Ne(new xs(.5,.1,4,24),n),[0,0,0],[0,0,-Math.PI/2]]],E:[[new Ne(new xs(.75,.1,2,24),n)]]},O={X:[[new Ne(g,s),[.5,0,0],[0,0,-Math.PI/2]],[new Ne(M,s),[0,0,0],[0,0,-Math.PI/2]],[new Ne(g,s),[-.5,0,0],[0,0,Math.PI/2]]],Y:[[new Ne(g,o),[0,.5,0]],[new Ne(M,o)],[new Ne(g,o),[0,-.5,0],[0,0,Math.PI]]],Z:[[new Ne(g,a),[0,0,.5],[Math.PI/2,0,0]],[new Ne(M,a),[0,0,0],[Math.PI/2,0,0]],[new Ne(g,a),[0,0,-.5],[-Math.PI/2,0,0]]],XY:[[new Ne(new rn(.15,.15,.01),h),[.15,.15,0]]],YZ:[[new Ne(new rn(.15,.15,.01),c),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new Ne(new rn(.15,.15,.01),l),[.15,0,.15],[-Math.PI/2,0,0]]],XYZ:[[new Ne(new rn(.1,.1,.1),d)]]},W={X:[[new Ne(new Hn(.2,0,.6,4),n),[.3,0,0],[0,0,-Math.PI/2]],[new Ne(new Hn(.2,0,.6,4),n),[-.3,0,0],[0,0,Math.PI/2]]],Y:[[new Ne(new Hn(.2,0,.6,4),n),[0,.3,0]],[new Ne(new Hn(.2,0,.6,4),n),[0,-.3,0],[0,0,Math.PI]]],Z:[[new Ne(new Hn(.2,0,.6,4),n),[0,0,.3],[Math.PI/2,0,0]],[new Ne(new Hn(.2,0,.6,4),n),[0,0,-.3],[-Math.PI/2,0,0]]],XY:[[new Ne(new rn(.2,.2,.01),n),[.15,.15,0]]],YZ:[[new Ne(new rn(.2,.2,.01),n),[0,.15,.15],[0,Math.PI/2,0]]],XZ:[[new Ne(new rn(.2,.2,.01),n),[.15,0,.15],[-Math.PI/2,0,0]]],XYZ:[[new Ne(new rn(.2,.2,.2),n),[0,0,0]]]},j={X:[[new Ai(_,r),[-1e3,0,0],null,[1e6,1,1],"helper"]],Y:[[new Ai(_,r),[0,-1e3,0],[0,0,Math.PI/2],[1e6,1,1],"helper"]],Z:[[new Ai(_,r),[0,0,-1e3],[0,-Math.PI/2,0],[1e6,1,1],"helper"]]};function F(Y){const ie=new on;for(const $ in Y)for(let re=Y[$].length;re--;){const ne=Y[$][re][0].clone(),K=Y[$][re][1],se=Y[$][re][2],de=Y[$][re][3],he=Y[$][re][4];ne.name=$,ne.tag=he,K&&ne.position.set(K[0],K[1],K[2]),se&&ne.rotation.set(se[0],se[1],se[2]),de&&ne.scale.set(de[0],de[1],de[2]),ne.updateMatrix();const ae=ne.geometry.clone();ae.applyMatrix4(ne.matrix),ne.geometry=ae,ne.renderOrder=1/0,ne.position.set(0,0,0),ne.rotation.set(0,0,0),ne.scale.set(1,1,1),ie.add(ne)}return ie}this.gizmo={},this.picker={},this.helper={},this.add(this.gizmo.translate=F(C)),this.add(this.gizmo.rotate=F(A)),this.add(this.gizmo.scale=F(O)),this.add(this.picker.translate=F(R)),this.add(this.picker.rotate=F(D)),this.add(this.picker.scale=F(W)),this.add(this.helper.translate=F(v)),this.add(this.helper.rotate=F(B)),this.add(this.helper.scale=F(j)),this.picker.translate.visible=!1,this.picker.rotate.visible=!1,this.picker.scale.visible=!1}updateMatrixWorld(e){const n=(this.mode==="scale"?"local":this.space)==="local"?this.worldQuaternion:Ql;this.gizmo.translate.visible=this.mode==="translate",this.gizmo.rotate.visible=this.mode==="rotate",this.gizmo.scale.visible=this.mode==="scale",this.helper.translate.visible=this.mode==="translate",this.helper.rotate.visible=this.mode==="rotate",this.helper.scale.visible=this.mode==="scale";let r=[];r=r.concat(this.picker[this.mode].children),r=r.concat(this.gizmo[this.mode].children),r=r.concat(this.helper[this.mode].children);for(let s=0;s<r.length;s++){const o=r[s];o.visible=!0,o.rotation.set(0,0,0),o.position.copy(this.worldPosition);let a;if(this.camera.isOrthographicCamera?a=(this.camera.top-this.camera.bottom)/this.camera.zoom:a=this.worldPosition.distanceTo(this.cameraPosition)*Math.min(1.9*Math.tan(Math.PI*this.camera.fov/360)/this.camera.zoom,7),o.scale.set(1,1,1).multiplyScalar(a*this.size/4),o.tag==="helper"){o.visible=!1,o.name==="AXIS"?(o.visible=!!this.axis,this.axis==="X"&&(en.setFromEuler(Nl.set(0,0,0)),o.quaternion.copy(n).multiply(en),Math.abs(zt.copy(ca).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="Y"&&(en.setFromEuler(Nl.set(0,0,Math.PI/2)),o.quaternion.copy(n).multiply(en),Math.abs(zt.copy(_s).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="Z"&&(en.setFromEuler(Nl.set(0,Math.PI/2,0)),o.quaternion.copy(n).multiply(en),Math.abs(zt.copy(ua).applyQuaternion(n).dot(this.eye))>.9&&(o.visible=!1)),this.axis==="XYZE"&&(en.setFromEuler(Nl.set(0,Math.PI/2,0)),zt.copy(this.rotationAxis),o.quaternion.setFromRotationMatrix(Gg.lookAt(Hg,zt,_s)),o.quaternion.multiply(en),o.visible=this.dragging),this.axis==="E"&&(o.visible=!1)):o.name==="START"?(o.position.copy(this.worldPositionStart),o.visible=this.dragging):o.name==="END"?(o.position.copy(this.worldPosition),o.visible=this.dragging):o.name==="DELTA"?(o.position.copy(this.worldPositionStart),o.quaternion.copy(this.worldQuaternionStart),fn.set(1e-10,1e-10,1e-10).add(this.worldPositionStart).sub(this.worldPosition).multiplyScalar(-1),fn.applyQuaternion(this.worldQuaternionStart.clone().invert()),o.scale.copy(fn),o.visible=this.dragging):(o.quaternion.copy(n),this.dragging?o.position.copy(this.worldPositionStart):o.position.copy(this.worldPosition),this.axis&&(o.visible=this.axis.search(o.name)!==-1));continue}o.quaternion.copy(n),this.mode==="translate"||this.mode==="scale"?(o.name==="X"&&Math.abs(zt.copy(ca).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="Y"&&Math.abs(zt.copy(_s).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="Z"&&Math.abs(zt.copy(ua).applyQuaternion(n).dot(this.eye))>.99&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="XY"&&Math.abs(zt.copy(ua).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="YZ"&&Math.abs(zt.copy(ca).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1),o.name==="XZ"&&Math.abs(zt.copy(_s).applyQuaternion(n).dot(this.eye))<.2&&(o.scale.set(1e-10,1e-10,1e-10),o.visible=!1)):this.mode==="rotate"&&(Ul.copy(n),zt.copy(this.eye).applyQuaternion(en.copy(n).invert()),o.name.search("E")!==-1&&o.quaternion.setFromRotationMatrix(Gg.lookAt(this.eye,Hg,_s)),o.name==="X"&&(en.setFromAxisAngle(ca,Math.atan2(-zt.y,zt.z)),en.multiplyQuaternions(Ul,en),o.quaternion.copy(en)),o.name==="Y"&&(en.setFromAxisAngle(_s,Math.atan2(zt.x,zt.z)),en.multiplyQuaternions(Ul,en),o.quaternion.copy(en)),o.name==="Z"&&(en.setFromAxisAngle(ua,Math.atan2(zt.y,zt.x)),en.multiplyQuaternions(Ul,en),o.quaternion.copy(en))),o.visible=o.visible&&(o.name.indexOf("X")===-1||this.showX),o.visible=o.visible&&(o.name.indexOf("Y")===-1||this.showY),o.visible=o.visible&&(o.name.indexOf("Z")===-1||this.showZ),o.visible=o.visible&&(o.name.indexOf("E")===-1||this.showX&&this.showY&&this.showZ),o.visible=o.visible&&(o.name.indexOf("XY")===-1||this.showXY),o.visible=o.visible&&(o.name.indexOf("YZ")===-1||this.showYZ),o.visible=o.visible&&(o.name.indexOf("XZ")===-1||this.showXZ),o.visible=o.visible&&(o.name!=="E"||this.showE),o.visible=o.visible&&(o.name!=="XYZE"||this.showXYZE),o.material._color=o.material._color||o.material.color.clone(),o.material._opacity=o.material._opacity||o.material.opacity,o.material.color.copy(o.material._color),o.material.opacity=o.material._opacity,this.enabled&&this.axis&&(o.name===this.axis?(o.material.color.copy(this.materialLib.active.color),o.material.opacity=1):this.axis.split("").some(function(c){return o.name===c})&&(o.material.color.copy(this.materialLib.active.color),o.material.opacity=1))}super.updateMatrixWorld(e)}}class dR extends Ne{constructor(){super(new Ts(1e5,1e5,2,2),new Fa({visible:!1,wireframe:!0,side:Ci,transparent:!0,opacity:.1,toneMapped:!1})),this.isTransformControlsPlane=!0,this.type="TransformControlsPlane"}updateMatrixWorld(e){let t=this.space;switch(this.position.copy(this.worldPosition),this.mode==="scale"&&(t="local"),Ol.copy(ca).applyQuaternion(t==="local"?this.worldQuaternion:Ql),jo.copy(_s).applyQuaternion(t==="local"?this.worldQuaternion:Ql),Qo.copy(ua).applyQuaternion(t==="local"?this.worldQuaternion:Ql),zt.copy(jo),this.mode){case"translate":case"scale":switch(this.axis){case"X":zt.copy(this.eye).cross(Ol),tr.copy(Ol).cross(zt);break;case"Y":zt.copy(this.eye).cross(jo),tr.copy(jo).cross(zt);break;case"Z":zt.copy(this.eye).cross(Qo),tr.copy(Qo).cross(zt);break;case"XY":tr.copy(Qo);break;case"YZ":tr.copy(Ol);break;case"XZ":zt.copy(Qo),tr.copy(jo);break;case"XYZ":case"E":tr.set(0,0,0);break}break;default:tr.set(0,0,0)}tr.length()===0?this.quaternion.copy(this.cameraQuaternion):(Sc.lookAt(fn.set(0,0,0),tr,zt),this.quaternion.setFromRotationMatrix(Sc)),super.updateMatrixWorld(e)}}De.line={worldUnits:{value:1},linewidth:{value:1},resolution:{value:new Ue},dashOffset:{value:0},dashScale:{value:1},dashSize:{value:1},gapSize:{value:1}};li.line={uniforms:vd.merge([De.common,De.fog,De.line]),vertexShader:`
		#include <common>
		#include <color_pars_vertex>
		#include <fog_pars_vertex>
		#include <logdepthbuf_pars_vertex>
		#include <clipping_planes_pars_vertex>

		uniform float linewidth;
		uniform vec2 resolution;

		attribute vec3 instanceStart;
		attribute vec3 instanceEnd;

		attribute vec3 instanceColorStart;
		attribute vec3 instanceColorEnd;

		#ifdef WORLD_UNITS

			varying vec4 worldPos;
			varying vec3 worldStart;
			varying vec3 worldEnd;

			#ifdef USE_DASH

				varying vec2 vUv;

			#endif

		#else

			varying vec2 vUv;

		#endif

		#ifdef USE_DASH

			uniform float dashScale;
			attribute float instanceDistanceStart;
			attribute float instanceDistanceEnd;
			varying float vLineDistance;

		#endif

		float trimSegmentAlpha( const in vec4 start, const in vec4 end ) {

			// compute the interpolation factor needed to trim the segment so it terminates
			// between the camera plane and the near plane

			// conservative estimate of the near plane
			float a = projectionMatrix[ 2 ][ 2 ]; // 3nd entry in 3th column
			float b = projectionMatrix[ 3 ][ 2 ]; // 3nd entry in 4th column

			// we need different nearEstimate formula for reversed and default depth buffer
			// a is positive with a reversed depth buffer so it can be used for controlling the code flow
			float nearEstimate = ( a > 0.0 ) ? ( - b / ( a + 1.0 ) ) : ( - 0.5 * b / a );

			return ( nearEstimate - start.z ) / ( end.z - start.z );

		}

		void main() {

			#ifdef USE_COLOR

				vColor.xyz = ( position.y < 0.5 ) ? instanceColorStart : instanceColorEnd;

			#endif

			float aspect = resolution.x / resolution.y;

			// camera space
			vec4 start = modelViewMatrix * vec4( instanceStart, 1.0 );
			vec4 end = modelViewMatrix * vec4( instanceEnd, 1.0 );

			#ifdef USE_DASH

				float lineDistanceStart = dashScale * instanceDistanceStart;
				float lineDistanceEnd = dashScale * instanceDistanceEnd;

			#endif

			#ifdef WORLD_UNITS

				worldStart = start.xyz;
				worldEnd = end.xyz;

			#else

				vUv = uv;

			#endif

			// special case for perspective projection, and segments that terminate either in, or behind, the camera plane
			// clearly the gpu firmware has a way of addressing this issue when projecting into ndc space
			// but we need to perform ndc-space calculations in the shader, so we must address this issue directly
			// perhaps there is a more elegant solution -- WestLangley

			bool perspective = ( projectionMatrix[ 2 ][ 3 ] == - 1.0 ); // 4th entry in the 3rd column

			if ( perspective ) {

				if ( start.z < 0.0 && end.z >= 0.0 ) {

					float alpha = trimSegmentAlpha( start, end );
					end.xyz = mix( start.xyz, end.xyz, alpha );

					#ifdef USE_DASH

						lineDistanceEnd = mix( lineDistanceStart, lineDistanceEnd, alpha );

					#endif

				} else if ( end.z < 0.0 && start.z >= 0.0 ) {

					float alpha = trimSegmentAlpha( end, start );
					start.xyz = mix( end.xyz, start.xyz, alpha );

					#ifdef USE_DASH

						lineDistanceStart = mix( lineDistanceEnd, lineDistanceStart, alpha );

					#endif

				}

			}

			#ifdef USE_DASH

				vLineDistance = ( position.y < 0.5 ) ? lineDistanceStart : lineDistanceEnd;
				vUv = uv;

			#endif

			// clip space
			vec4 clipStart = projectionMatrix * start;
			vec4 clipEnd = projectionMatrix * end;

			// ndc space
			vec3 ndcStart = clipStart.xyz / clipStart.w;
			vec3 ndcEnd = clipEnd.xyz / clipEnd.w;

			// direction
			vec2 dir = ndcEnd.xy - ndcStart.xy;

			// account for clip-space aspect ratio
			dir.x *= aspect;
			dir = normalize( dir );

			#ifdef WORLD_UNITS

				vec3 worldDir = normalize( end.xyz - start.xyz );
				vec3 tmpFwd = perspective ? normalize( mix( start.xyz, end.xyz, 0.5 ) ) : vec3( 0.0, 0.0, - 1.0 );
				vec3 worldUp = normalize( cross( worldDir, tmpFwd ) );
				vec3 worldFwd = cross( worldDir, worldUp );
				worldPos = position.y < 0.5 ? start: end;

				// height offset
				float hw = linewidth * 0.5;
				worldPos.xyz += position.x < 0.0 ? hw * worldUp : - hw * worldUp;

				// don't extend the line if we're rendering dashes because we
				// won't be rendering the endcaps
				#ifndef USE_DASH

					// cap extension
					worldPos.xyz += position.y < 0.5 ? - hw * worldDir : hw * worldDir;

					// add width to the box
					worldPos.xyz += worldFwd * hw;

					// endcaps
					if ( position.y > 1.0 || position.y < 0.0 ) {

						worldPos.xyz -= worldFwd * 2.0 * hw;

					}

				#endif

				// project the worldpos
				vec4 clip = projectionMatrix * worldPos;

				// shift the depth of the projected points so the line
				// segments overlap neatly
				vec3 clipPose = ( position.y < 0.5 ) ? ndcStart : ndcEnd;

				// only shift the depth of vertices in front of the camera (#35137)
				if ( clip.w > 0.0 ) clip.z = clipPose.z * clip.w;

			#else

				vec2 offset = vec2( dir.y, - dir.x );
				// undo aspect ratio adjustment
				dir.x /= aspect;
				offset.x /= aspect;

				// sign flip
				if ( position.x < 0.0 ) offset *= - 1.0;

				// endcaps
				if ( position.y < 0.0 ) {

					offset += - dir;

				} else if ( position.y > 1.0 ) {

					offset += dir;

				}

				// adjust for linewidth
				offset *= linewidth;

				// adjust for clip-space to screen-space conversion // maybe resolution should be based on viewport ...
				offset /= resolution.y;

				// select end
				vec4 clip = ( position.y < 0.5 ) ? clipStart : clipEnd;

				// back to clip space
				offset *= clip.w;

				clip.xy += offset;

			#endif

			gl_Position = clip;

			vec4 mvPosition = ( position.y < 0.5 ) ? start : end; // this is an approximation

			#include <logdepthbuf_vertex>
			#include <clipping_planes_vertex>
			#include <fog_vertex>

		}
		`,fragmentShader:`
		uniform vec3 diffuse;
		uniform float opacity;
		uniform float linewidth;

		#ifdef USE_DASH

			uniform float dashOffset;
			uniform float dashSize;
			uniform float gapSize;

		#endif

		varying float vLineDistance;

		#ifdef WORLD_UNITS

			varying vec4 worldPos;
			varying vec3 worldStart;
			varying vec3 worldEnd;

			#ifdef USE_DASH

				varying vec2 vUv;

			#endif

		#else

			varying vec2 vUv;

		#endif

		#include <common>
		#include <color_pars_fragment>
		#include <fog_pars_fragment>
		#include <logdepthbuf_pars_fragment>
		#include <clipping_planes_pars_fragment>

		vec2 closestLineToLine(vec3 p1, vec3 p2, vec3 p3, vec3 p4) {

			float mua;
			float mub;

			vec3 p13 = p1 - p3;
			vec3 p43 = p4 - p3;

			vec3 p21 = p2 - p1;

			float d1343 = dot( p13, p43 );
			float d4321 = dot( p43, p21 );
			float d1321 = dot( p13, p21 );
			float d4343 = dot( p43, p43 );
			float d2121 = dot( p21, p21 );

			float denom = d2121 * d4343 - d4321 * d4321;

			float numer = d1343 * d4321 - d1321 * d4343;

			mua = numer / denom;
			mua = clamp( mua, 0.0, 1.0 );
			mub = ( d1343 + d4321 * ( mua ) ) / d4343;
			mub = clamp( mub, 0.0, 1.0 );

			return vec2( mua, mub );

		}

		void main() {

			float alpha = opacity;
			vec4 diffuseColor = vec4( diffuse, alpha );

			#include <clipping_planes_fragment>

			#ifdef USE_DASH

				if ( vUv.y < - 1.0 || vUv.y > 1.0 ) discard; // discard endcaps

				if ( mod( vLineDistance + dashOffset, dashSize + gapSize ) > dashSize ) discard; // todo - FIX

			#endif

			#ifdef WORLD_UNITS

				float len;

				if ( isOrthographic ) {

					// View rays are parallel to the z axis so the distance reduces to camera-space XY
					vec2 lineDir = worldEnd.xy - worldStart.xy;
					float t = clamp( dot( worldPos.xy - worldStart.xy, lineDir ) / dot( lineDir, lineDir ), 0.0, 1.0 );
					len = length( worldStart.xy + lineDir * t - worldPos.xy );

				} else {

					// Find the closest points on the view ray and the line segment
					vec3 rayEnd = normalize( worldPos.xyz ) * 1e5;
					vec3 lineDir = worldEnd - worldStart;
					vec2 params = closestLineToLine( worldStart, worldEnd, vec3( 0.0, 0.0, 0.0 ), rayEnd );

					vec3 p1 = worldStart + lineDir * params.x;
					vec3 p2 = rayEnd * params.y;
					vec3 delta = p1 - p2;
					len = length( delta );

				}

				float norm = len / linewidth;

				#ifndef USE_DASH

					#ifdef USE_ALPHA_TO_COVERAGE

						float dnorm = fwidth( norm );
						alpha = 1.0 - smoothstep( 0.5 - dnorm, 0.5 + dnorm, norm );

					#else

						if ( norm > 0.5 ) {

							discard;

						}

					#endif

				#endif

			#else

				#ifdef USE_ALPHA_TO_COVERAGE

					// artifacts appear on some hardware if a derivative is taken within a conditional
					float a = vUv.x;
					float b = ( vUv.y > 0.0 ) ? vUv.y - 1.0 : vUv.y + 1.0;
					float len2 = a * a + b * b;
					float dlen = fwidth( len2 );

					if ( abs( vUv.y ) > 1.0 ) {

						alpha = 1.0 - smoothstep( 1.0 - dlen, 1.0 + dlen, len2 );

					}

				#else

					if ( abs( vUv.y ) > 1.0 ) {

						float a = vUv.x;
						float b = ( vUv.y > 0.0 ) ? vUv.y - 1.0 : vUv.y + 1.0;
						float len2 = a * a + b * b;

						if ( len2 > 1.0 ) discard;

					}

				#endif

			#endif

			#include <logdepthbuf_fragment>
			#include <color_fragment>

			gl_FragColor = vec4( diffuseColor.rgb, alpha );

			#include <tonemapping_fragment>
			#include <colorspace_fragment>
			#include <fog_fragment>
			#include <premultiplied_alpha_fragment>

		}
		`};class bv extends is{constructor(e){super({type:"LineMaterial",uniforms:vd.clone(li.line.uniforms),vertexShader:li.line.vertexShader,fragmentShader:li.line.fragmentShader,clipping:!0}),this.isLineMaterial=!0,this.setValues(e)}get color(){return this.uniforms.diffuse.value}set color(e){this.uniforms.diffuse.value=e}get worldUnits(){return"WORLD_UNITS"in this.defines}set worldUnits(e){e===!0!==this.worldUnits&&(this.needsUpdate=!0),e===!0?this.defines.WORLD_UNITS="":delete this.defines.WORLD_UNITS}get linewidth(){return this.uniforms.linewidth.value}set linewidth(e){this.uniforms.linewidth&&(this.uniforms.linewidth.value=e)}get dashed(){return"USE_DASH"in this.defines}set dashed(e){e===!0!==this.dashed&&(this.needsUpdate=!0),e===!0?this.defines.USE_DASH="":delete this.defines.USE_DASH}get dashScale(){return this.uniforms.dashScale.value}set dashScale(e){this.uniforms.dashScale.value=e}get dashSize(){return this.uniforms.dashSize.value}set dashSize(e){this.uniforms.dashSize.value=e}get dashOffset(){return this.uniforms.dashOffset.value}set dashOffset(e){this.uniforms.dashOffset.value=e}get gapSize(){return this.uniforms.gapSize.value}set gapSize(e){this.uniforms.gapSize.value=e}get opacity(){return this.uniforms.opacity.value}set opacity(e){this.uniforms&&(this.uniforms.opacity.value=e)}get resolution(){return this.uniforms.resolution.value}set resolution(e){this.uniforms.resolution.value.copy(e)}get alphaToCoverage(){return"USE_ALPHA_TO_COVERAGE"in this.defines}set alphaToCoverage(e){this.defines&&(e===!0!==this.alphaToCoverage&&(this.needsUpdate=!0),e===!0?this.defines.USE_ALPHA_TO_COVERAGE="":delete this.defines.USE_ALPHA_TO_COVERAGE)}}const Vg=new hr,Fl=new H;class Ev extends Gb{constructor(){super(),this.isLineSegmentsGeometry=!0,this.type="LineSegmentsGeometry";const e=[-1,2,0,1,2,0,-1,1,0,1,1,0,-1,0,0,1,0,0,-1,-1,0,1,-1,0],t=[-1,2,1,2,-1,1,1,1,-1,-1,1,-1,-1,-2,1,-2],n=[0,2,1,2,3,1,2,4,3,4,5,3,4,6,5,6,7,5];this.setIndex(n),this.setAttribute("position",new gt(e,3)),this.setAttribute("uv",new gt(t,2))}applyMatrix4(e){const t=this.attributes.instanceStart,n=this.attributes.instanceEnd;return t!==void 0&&(t.applyMatrix4(e),n.applyMatrix4(e),t.needsUpdate=!0),this.boundingBox!==null&&this.computeBoundingBox(),this.boundingSphere!==null&&this.computeBoundingSphere(),this}setPositions(e){let t;e instanceof Float32Array?t=e:Array.isArray(e)&&(t=new Float32Array(e));const n=new Cf(t,6,1);return this.setAttribute("instanceStart",new Qr(n,3,0)),this.setAttribute("instanceEnd",new Qr(n,3,3)),this.instanceCount=this.attributes.instanceStart.count,this.computeBoundingBox(),this.computeBoundingSphere(),this}setColors(e){let t;e instanceof Float32Array?t=e:Array.isArray(e)&&(t=new Float32Array(e));const n=new Cf(t,6,1);return this.setAttribute("instanceColorStart",new Qr(n,3,0)),this.setAttribute("instanceColorEnd",new Qr(n,3,3)),this}fromWireframeGeometry(e){return this.setPositions(e.attributes.position.array),this}fromEdgesGeometry(e){return this.setPositions(e.attributes.position.array),this}fromMesh(e){return this.fromWireframeGeometry(new Lb(e.geometry)),this}fromLineSegments(e){const t=e.geometry;return this.setPositions(t.attributes.position.array),this}computeBoundingBox(){this.boundingBox===null&&(this.boundingBox=new hr);const e=this.attributes.instanceStart,t=this.attributes.instanceEnd;e!==void 0&&t!==void 0&&(this.boundingBox.setFromBufferAttribute(e),Vg.setFromBufferAttribute(t),this.boundingBox.union(Vg))}computeBoundingSphere(){this.boundingSphere===null&&(this.boundingSphere=new Dr),this.boundingBox===null&&this.computeBoundingBox();const e=this.attributes.instanceStart,t=this.attributes.instanceEnd;if(e!==void 0&&t!==void 0){const n=this.boundingSphere.center;this.boundingBox.getCenter(n);let r=0;for(let s=0,o=e.count;s<o;s++)Fl.fromBufferAttribute(e,s),r=Math.max(r,n.distanceToSquared(Fl)),Fl.fromBufferAttribute(t,s),r=Math.max(r,n.distanceToSquared(Fl));this.boundingSphere.radius=Math.sqrt(r),isNaN(this.boundingSphere.radius)&&console.error("THREE.LineSegmentsGeometry.computeBoundingSphere(): Computed radius is NaN. The instanced position data is likely to have NaN values.",this)}}toJSON(){}}const ph=new Wt,Wg=new H,Xg=new H,Bn=new Wt,zn=new Wt,nr=new Wt,mh=new H,gh=new St,Gn=new qb,Yg=new H,kl=new hr,Bl=new Dr,ir=new Wt;let sr,Ss;function qg(i,e,t){return ir.set(0,0,-e,1).applyMatrix4(i.projectionMatrix),ir.multiplyScalar(1/ir.w),ir.x=Ss/t.width,ir.y=Ss/t.height,ir.applyMatrix4(i.projectionMatrixInverse),ir.multiplyScalar(1/ir.w),Math.abs(Math.max(ir.x,ir.y))}function pR(i,e){const t=i.matrixWorld,n=i.geometry,r=n.attributes.instanceStart,s=n.attributes.instanceEnd,o=Math.min(n.instanceCount,r.count);for(let a=0,c=o;a<c;a++){Gn.start.fromBufferAttribute(r,a),Gn.end.fromBufferAttribute(s,a),Gn.applyMatrix4(t);const l=new H,h=new H;sr.distanceSqToSegment(Gn.start,Gn.end,h,l),h.distanceTo(l)<Ss*.5&&e.push({point:h,pointOnLine:l,distance:sr.origin.distanceTo(h),object:i,face:null,faceIndex:a,uv:null,uv1:null})}}function mR(i,e,t){const n=e.projectionMatrix,s=i.material.resolution,o=i.matrixWorld,a=i.geometry,c=a.attributes.instanceStart,l=a.attributes.instanceEnd,h=Math.min(a.instanceCount,c.count),d=-e.near;sr.at(1,nr),nr.w=1,nr.applyMatrix4(e.matrixWorldInverse),nr.applyMatrix4(n),nr.multiplyScalar(1/nr.w),nr.x*=s.x/2,nr.y*=s.y/2,nr.z=0,mh.copy(nr),gh.multiplyMatrices(e.matrixWorldInverse,o);for(let f=0,p=h;f<p;f++){if(Bn.fromBufferAttribute(c,f),zn.fromBufferAttribute(l,f),Bn.w=1,zn.w=1,Bn.applyMatrix4(gh),zn.applyMatrix4(gh),Bn.z>d&&zn.z>d)continue;if(Bn.z>d){const S=Bn.z-zn.z,b=(Bn.z-d)/S;Bn.lerp(zn,b)}else if(zn.z>d){const S=zn.z-Bn.z,b=(zn.z-d)/S;zn.lerp(Bn,b)}Bn.applyMatrix4(n),zn.applyMatrix4(n),Bn.multiplyScalar(1/Bn.w),zn.multiplyScalar(1/zn.w),Bn.x*=s.x/2,Bn.y*=s.y/2,zn.x*=s.x/2,zn.y*=s.y/2,Gn.start.copy(Bn),Gn.start.z=0,Gn.end.copy(zn),Gn.end.z=0;const E=Gn.closestPointToPointParameter(mh,!0);Gn.at(E,Yg);const g=H_.lerp(Bn.z,zn.z,E),_=g>=-1&&g<=1,M=mh.distanceTo(Yg)<Ss*.5;if(_&&M){Gn.start.fromBufferAttribute(c,f),Gn.end.fromBufferAttribute(l,f),Gn.start.applyMatrix4(o),Gn.end.applyMatrix4(o);const S=new H,b=new H;sr.distanceSqToSegment(Gn.start,Gn.end,b,S),t.push({point:b,pointOnLine:S,distance:sr.origin.distanceTo(b),object:i,face:null,faceIndex:f,uv:null,uv1:null})}}}class gR extends Ne{constructor(e=new Ev,t=new bv({color:Math.random()*16777215})){super(e,t),this.isLineSegments2=!0,this.type="LineSegments2"}computeLineDistances(){const e=this.geometry,t=e.attributes.instanceStart,n=e.attributes.instanceEnd,r=new Float32Array(2*t.count);for(let o=0,a=0,c=t.count;o<c;o++,a+=2)Wg.fromBufferAttribute(t,o),Xg.fromBufferAttribute(n,o),r[a]=a===0?0:r[a-1],r[a+1]=r[a]+Wg.distanceTo(Xg);const s=new Cf(r,2,1);return e.setAttribute("instanceDistanceStart",new Qr(s,1,0)),e.setAttribute("instanceDistanceEnd",new Qr(s,1,1)),this}raycast(e,t){const n=this.material.worldUnits,r=e.camera;if(r===null&&!n&&console.error('LineSegments2: "Raycaster.camera" needs to be set in order to raycast against LineSegments2 while worldUnits is set to false.'),n===!1&&(this.material.resolution.x===0||this.material.resolution.y===0))return;const s=e.params.Line2!==void 0&&e.params.Line2.threshold||0;sr=e.ray;const o=this.matrixWorld,a=this.geometry,c=this.material;Ss=c.linewidth+s,a.boundingSphere===null&&a.computeBoundingSphere(),Bl.copy(a.boundingSphere).applyMatrix4(o);let l;if(n)l=Ss*.5;else{const d=Math.max(r.near,Bl.distanceToPoint(sr.origin));l=qg(r,d,c.resolution)}if(Bl.radius+=l,sr.intersectsSphere(Bl)===!1)return;a.boundingBox===null&&a.computeBoundingBox(),kl.copy(a.boundingBox).applyMatrix4(o);let h;if(n)h=Ss*.5;else{const d=Math.max(r.near,kl.distanceToPoint(sr.origin));h=qg(r,d,c.resolution)}kl.expandByScalar(h),sr.intersectsBox(kl)!==!1&&(n?pR(this,t):mR(this,r,t))}onBeforeRender(e){const t=this.material.uniforms;t&&t.resolution&&(e.getViewport(ph),this.material.uniforms.resolution.value.set(ph.z,ph.w))}}function _R(i,e,t){if(i==null||!Number.isFinite(i))return[.55,.58,.62];if(i<e-1e-6||i>t+1e-6)return[.9,.1,.85];const n=[[0,[.17,.42,.85]],[.33,[.18,.7,.42]],[.66,[.9,.76,.16]],[1,[.85,.2,.17]]],r=Math.max(0,Math.min(1,(i-e)/Math.max(1e-9,t-e)));for(let s=1;s<n.length;s++)if(r<=n[s][0]){const[o,a]=n[s-1],[c,l]=n[s],h=(r-o)/(c-o);return[a[0]+h*(l[0]-a[0]),a[1]+h*(l[1]-a[1]),a[2]+h*(l[2]-a[2])]}return n[n.length-1][1]}class vR{constructor(e){this.container=e,this.renderer=new WT({antialias:!0,alpha:!1,powerPreference:"high-performance"}),this.renderer.setPixelRatio(Math.min(2,window.devicePixelRatio||1)),this.renderer.setClearColor(15988216),e.appendChild(this.renderer.domElement),this.renderer.domElement.setAttribute("aria-label","3-D view of the rig"),this.renderer.domElement.dataset.testid="scene",this.camera=new Hi(40,1,.05,100),this.camera.up.set(0,0,1),this.camera.position.set(5.2,-6.4,3.6),this.controls=new YT(this.camera,this.renderer.domElement),this.controls.target.set(0,0,1.4),this.controls.update(),this.controls.addEventListener("change",()=>this.requestRender()),this.scene.add(new kb(16777215,8425632,2.2));const t=new Hb(16777215,1.4);t.position.set(3,-4,8),this.scene.add(t),this.scene.add(this.fixed),this.gizmo=new sR(this.camera,this.renderer.domElement),this.gizmo.setSize(.8),this.gizmo.addEventListener("change",()=>this.requestRender()),this.gizmo.addEventListener("dragging-changed",n=>{const r=n.value;this.controls.enabled=!r,this.onGhostDrag?.(r)}),this.gizmo.addEventListener("objectChange",()=>{if(this.settingGhost||!this.ghost)return;const n=this.ghost.group,r=n.quaternion,s=jd(r.x,r.y,r.z,r.w),o=jv(s),a=(c,l)=>Math.round(c/l)*l;this.onGhostMove?.([a(n.position.x,1e-4),a(n.position.y,1e-4),a(n.position.z,1e-4),a(o[0],.01),a(o[1],.01),a(o[2],.01)].map(c=>Number(c.toFixed(4))))}),this.scene.add(this.gizmo.getHelper()),this.ro=new ResizeObserver(()=>this.resize()),this.ro.observe(e),this.resize()}container;renderer;scene=new zM;camera;controls;gizmo;rig=null;fixed=new uo;body=null;ghost=null;path=null;points=null;voxels=null;needs=!1;raf=0;ro;renders=0;onGhostMove=null;onGhostDrag=null;settingGhost=!1;dispose(){cancelAnimationFrame(this.raf),this.ro.disconnect(),this.gizmo.dispose(),this.controls.dispose(),this.renderer.dispose(),this.renderer.domElement.remove()}resize(){const e=Math.max(50,this.container.clientWidth),t=Math.max(50,this.container.clientHeight);this.renderer.setSize(e,t,!1),this.camera.aspect=e/t,this.camera.updateProjectionMatrix();for(const n of[this.body,this.ghost])n&&n.cables.material.resolution.set(e,t);this.renderNow()}requestRender(){this.needs||(this.needs=!0,this.raf=requestAnimationFrame(()=>{this.needs=!1,this.renderNow()}))}renderNow(){this.renderer.render(this.scene,this.camera),this.renders++}setRig(e){if(this.rig===e)return;this.rig=e,this.fixed.clear();const[t,n,r,s]=e.footprint(),o=Math.max(n-t,s-r)*1.35+1,a=new $b(o,Math.round(o*2),10134706,13686494);a.rotation.x=Math.PI/2,a.position.set((t+n)/2,(r+s)/2,e.floorZ),this.fixed.add(a);const c=new Ne(new Ts(o,o),new eo({color:15001838}));c.position.set((t+n)/2,(r+s)/2,e.floorZ-.002),this.fixed.add(c);const l=new Ne(new Ts(n-t+.6,s-r+.6),new Fa({color:9413567,transparent:!0,opacity:.12,side:Ci,depthWrite:!1}));l.position.set((t+n)/2,(r+s)/2,e.ceilingZ),this.fixed.add(l);const h=new Ia(.05,16,10),d=new eo({color:3686733}),f=new Set,p=[];for(const m of e.anchors){const E=m.map(_=>_.toFixed(4)).join(",");if(f.has(E))continue;f.add(E);const g=new Ne(h,d);g.position.set(m[0],m[1],m[2]),this.fixed.add(g),Math.abs(m[2]-e.ceilingZ)<1e-6&&p.push(new H(m[0],m[1],m[2]))}if(p.length>=3){const m=new JM(new Xt().setFromPoints(p),new rr({color:7042953}));this.fixed.add(m)}this.fixed.add(new Kb(.5)),this.body&&this.scene.remove(this.body.group,this.body.cables),this.ghost&&(this.gizmo.detach(),this.scene.remove(this.ghost.group,this.ghost.cables)),this.body=this.makeBody(e,!1),this.ghost=this.makeBody(e,!0),this.body.group.visible=this.body.cables.visible=!1,this.ghost.group.visible=this.ghost.cables.visible=!1,this.resize(),this.requestRender()}makeBody(e,t){const n=new uo,r=e.box,s=new eo({color:t?5809919:10135480,transparent:!0,opacity:t?.35:.75,depthWrite:!t}),o=new rn(2*r.half_extents_m[0],2*r.half_extents_m[1],2*r.half_extents_m[2]),a=new Ne(o,s);a.position.set(r.center_m[0],r.center_m[1],r.center_m[2]),n.add(a);const c=new _a(new qm(o),new rr({color:t?2060267:3752526}));c.position.copy(a.position),n.add(c);const l=e.attachments.filter(S=>Math.abs(S[2])<1e-6),h=[];for(const S of l)h.some(b=>Math.hypot(b[0]-S[0],b[1]-S[1])<1e-6)||h.push(S);h.sort((S,b)=>Math.atan2(S[1],S[0])-Math.atan2(b[1],b[0]));const d=new tv(h.map(S=>new Ue(S[0],S[1]))),f=new Ne(new _d(d),new eo({color:t?5809919:7240588,transparent:!0,opacity:t?.3:.9,side:Ci,depthWrite:!t}));n.add(f);const p=e.attachments.filter(S=>S[2]<-1e-6);if(p.length){const S=[];for(const b of p)S.push(new H(0,0,0),new H(b[0],b[1],b[2]));n.add(new _a(new Xt().setFromPoints(S),new rr({color:t?2060267:3752526})))}const m=new Zb(new H(1,0,0),new H(0,0,.02),.45,t?2060267:13574702,.1,.06);n.add(m);const E=new Ne(new Ia(.035,12,8),new eo({color:14715392}));E.position.set(e.riderPoint[0],e.riderPoint[1],e.riderPoint[2]),n.add(E);const g=new Ev;g.setPositions(new Float32Array(e.n*6)),g.setColors(new Float32Array(e.n*6).fill(.5));const _=new bv({linewidth:t?2:3.5,vertexColors:!0,transparent:t,opacity:t?.75:1,dashed:!1}),M=new gR(g,_);return M.frustumCulled=!1,this.scene.add(n,M),{group:n,cables:M,box:a,boxMat:s,edges:c,plate:f}}placeBody(e,t,n,r,s,o,a,c=!1){const l=this.rig;e.group.position.set(t[0],t[1],t[2]);const h=r??Qv(n);e.group.quaternion.set(h[0],h[1],h[2],h[3]);const d=l.attachmentsWorld(t,n),f=e.cables.geometry,p=f.getAttribute("instanceStart"),m=p.data.array,E=f.getAttribute("instanceColorStart"),g=E.data.array;for(let _=0;_<l.n;_++){const M=l.anchors[_],S=d[_];m.set([M[0],M[1],M[2],S[0],S[1],S[2]],6*_);const b=c?[.85,.2,.17]:_R(s?s[_]:null,o,a);g.set([b[0],b[1],b[2],b[0],b[1],b[2]],6*_)}p.data.needsUpdate=!0,E.data.needsUpdate=!0,e.group.visible=e.cables.visible=!0}setGhost(e,t,n,r,s,o){if(!this.rig||!this.ghost)return;const a=this.ghost;if(!e){a.group.visible=a.cables.visible=!1,this.gizmo.detach(),this.requestRender();return}this.settingGhost=!0;const c=p0(e[3],e[4],e[5]);this.placeBody(a,e,c,null,t,r,s),a.boxMat.color.set(n===!1?14234667:5809919),a.plate.material.color.set(n===!1?14234667:5809919),a.edges.material.color.set(n===!1?13574702:2060267),o?this.gizmo.object!==a.group&&this.gizmo.attach(a.group):this.gizmo.detach(),this.settingGhost=!1,this.requestRender()}setTrackPose(e,t,n,r=0,s=1,o=!0){if(!(!this.rig||!this.body)){if(!e||!t)this.body.group.visible=this.body.cables.visible=!1;else{const a=jd(t[0],t[1],t[2],t[3]);this.placeBody(this.body,e,a,[t[0],t[1],t[2],t[3]],n??null,r,s)}o?this.renderNow():this.requestRender()}}setGizmoMode(e){this.gizmo.setMode(e),this.gizmo.setSpace(e==="rotate"?"local":"world"),this.requestRender()}setPath(e,t,n){if(this.path&&(this.scene.remove(this.path),this.path.geometry.dispose(),this.path=null),e&&e.length>=6){const r=new Xt;r.setAttribute("position",new Di(e,3)),this.path=new Ai(r,new rr({color:8540383,transparent:!0,opacity:.6})),this.scene.add(this.path)}if(this.points&&(this.scene.remove(this.points),this.points.geometry.dispose(),this.points=null),t.length){const r=new Xt,s=new Float32Array(t.length*3),o=new Float32Array(t.length*3);t.forEach((a,c)=>{s.set([a[0],a[1],a[2]],3*c),o.set(c===n?[.9,.5,0]:[.12,.43,.92],3*c)}),r.setAttribute("position",new Di(s,3)),r.setAttribute("color",new Di(o,3)),this.points=new jM(r,new q_({size:7,sizeAttenuation:!1,vertexColors:!0})),this.scene.add(this.points)}this.requestRender()}setWorkspace(e){if(this.voxels&&(this.scene.remove(this.voxels),this.voxels=null),!e){this.requestRender();return}const[t,n,r]=e.grid,s=e.bounds.map((a,c)=>(a[1]-a[0])/e.grid[c]),o=(a,c)=>e.bounds[c][0]+(a+.5)*s[c];if(e.feasible){const a=e.feasible,c=(m,E,g)=>m<0||E<0||g<0||m>=t||E>=n||g>=r?0:a[(m*n+E)*r+g],l=[];for(let m=0;m<t;m++)for(let E=0;E<n;E++)for(let g=0;g<r;g++)c(m,E,g)&&(c(m-1,E,g)&&c(m+1,E,g)&&c(m,E-1,g)&&c(m,E+1,g)&&c(m,E,g-1)&&c(m,E,g+1)||l.push([o(m,0),o(E,1),o(g,2)]));const h=new rn(s[0]*.92,s[1]*.92,s[2]*.92),d=new eo({color:3126179,transparent:!0,opacity:.18,depthWrite:!1}),f=new Bm(h,d,Math.max(1,l.length)),p=new St;l.forEach((m,E)=>{p.makeTranslation(m[0],m[1],m[2]),f.setMatrixAt(E,p)}),f.count=l.length,f.instanceMatrix.needsUpdate=!0,this.voxels=f}else if(e.extent){const a=e.extent,c=new rn(a[0][1]-a[0][0]+s[0],a[1][1]-a[1][0]+s[1],a[2][1]-a[2][0]+s[2]),l=new _a(new qm(c),new rr({color:3126179}));l.position.set((a[0][0]+a[0][1])/2,(a[1][0]+a[1][1])/2,(a[2][0]+a[2][1])/2),this.voxels=l}this.voxels&&this.scene.add(this.voxels),this.requestRender()}get voxelCount(){return this.voxels instanceof Bm?this.voxels.count:this.voxels?1:0}frame(){if(!this.rig)return;const[e,t,n,r]=this.rig.footprint(),s=new H((e+t)/2,(n+r)/2,(this.rig.floorZ+this.rig.ceilingZ)/2),o=Math.max(t-e,r-n,this.rig.ceilingZ-this.rig.floorZ);this.controls.target.copy(s),this.camera.position.set(s.x+1.1*o,s.y-1.35*o,s.z+.55*o),this.controls.update(),this.requestRender()}}function xR(i,e){const t=atob(i),n=new Uint8Array(e);for(let r=0;r<e;r++)n[r]=t.charCodeAt(r>>3)>>7-(r&7)&1;return n}function $g(i){const e=i.report;if(!e?.bounds_m||!e.grid)return null;const t=e.grid[0]*e.grid[1]*e.grid[2];return{bounds:e.bounds_m,grid:e.grid,feasible:e.feasible_mask?.data?xR(e.feasible_mask.data,t):null,extent:e.feasible_extent_m??null}}function wv(i){const e=oi(null),t=oi(null),[n,r]=xt("translate"),s=oi(i);s.current=i,gn(()=>{const f=new vR(e.current);t.current=f,f.onGhostMove=m=>s.current.onGhostMove?.(m),f.onGhostDrag=m=>s.current.onGhostDrag?.(m),i.onScene(f),window.__vssScene=f;const p=m=>{const E=m.target;E&&(E.tagName==="INPUT"||E.tagName==="TEXTAREA"||E.tagName==="SELECT")||m.ctrlKey||m.metaKey||m.altKey||(m.key==="w"||m.key==="W"?r("translate"):m.key==="e"||m.key==="E"?r("rotate"):(m.key==="f"||m.key==="F")&&f.frame())};return addEventListener("keydown",p),()=>{removeEventListener("keydown",p),i.onScene(null),f.dispose(),t.current=null}},[]),gn(()=>{i.rig&&(t.current?.setRig(i.rig),t.current?.frame())},[i.rig]),gn(()=>{t.current?.setGizmoMode(n)},[n]);const o=i.ghost,a=o.statics,c=i.rig?.limits,l=c?.tension_min_N??0,h=c?.tension_max_N??1;gn(()=>{const f=t.current;if(!f||!i.rig)return;const p=a&&o.pose&&a.pose.every((m,E)=>Math.abs(m-o.pose[E])<1e-9);f.setGhost(o.pose,p?a.tensions:null,p?a.feasible:null,l,h,o.editable)});const d=a&&!a.feasible;return T("div",{class:"card",style:{height:"100%"},children:[T("div",{ref:e,style:{position:"absolute",inset:0}}),T("div",{class:"overlay tl row",style:{gap:"4px"},children:[T("button",{class:`small ${n==="translate"?"primary":""}`,onClick:()=>r("translate"),title:"Gizmo: move (W)",children:["Move ",T("kbd",{children:"W"})]}),T("button",{class:`small ${n==="rotate"?"primary":""}`,onClick:()=>r("rotate"),title:"Gizmo: rotate (E)",children:["Rotate ",T("kbd",{children:"E"})]}),T("button",{class:"small",onClick:()=>t.current?.frame(),title:"Frame the rig (F)",children:["Frame ",T("kbd",{children:"F"})]})]}),o.pose&&T("div",{class:`overlay tr readout ${d?"infeasible":""}`,"data-testid":"readout","data-feasible":a?String(a.feasible):"",children:[T("div",{class:"row",children:[T("b",{children:o.label}),T("span",{class:"spacer"}),o.pending&&T("span",{class:"muted",children:"…"})]}),a?T(lr,{children:[T("div",{class:a.feasible?"ok":"bad","data-testid":"margin",children:a.feasible?`Static tension margin ${a.margin.toFixed(1)} N (needs ${a.required} N)`:a.lengthsInRange?`Outside the feasible workspace: margin ${a.margin.toFixed(1)} N < ${a.required} N`:"Outside the feasible workspace: a cable length is out of range"}),T("table",{children:[T("thead",{children:T("tr",{children:[T("td",{class:"muted",children:"cable"}),T("td",{class:"muted",children:"length m"}),T("td",{class:"muted",children:"tension N"})]})}),T("tbody",{children:a.lengths.map((f,p)=>T("tr",{children:[T("td",{children:p+1}),T("td",{class:c&&(c.length_min_m!==null&&f<c.length_min_m||c.length_max_m!==null&&f>c.length_max_m)?"bad":"",children:f.toFixed(4)}),T("td",{class:a.tensions[p]<l||a.tensions[p]>h?"bad":"",children:a.tensions[p].toFixed(1)})]},p))})]})]}):T("div",{class:"muted",children:"computing statics…"}),o.editable&&T("div",{class:"muted",style:{marginTop:"4px"},children:"drag the gizmo to move the keyframe"})]}),T("div",{class:"overlay bl",children:[i.trackInfo,T("div",{children:[T("span",{class:"legend-bar"})," ",T("span",{class:"muted",children:["tension ",l.toFixed(0)," … ",h.toFixed(0)," N"]})," ",T("span",{class:"swatch",style:{background:"#e61ad9"}}),T("span",{class:"muted",children:"out of range"})]})]}),T(yR,{api:i.api,rigRef:i.rigRef,scene:t,orientation:o.pose?o.pose.slice(3):[0,0,0],margin:i.defaultMargin})]})}function yR({api:i,rigRef:e,scene:t,orientation:n,margin:r}){const[s,o]=xt(!1),[a,c]=xt("24"),[l,h]=xt("0"),[d,f]=xt(null),[p,m]=xt(""),[E,g]=xt(!1),[_,M]=xt(null),S=async()=>{m(""),f(null);try{const C={grid:Number(a),accel_m_s2:Number(l),margin_N:r,orientation_deg:n.map(B=>Math.round(B*100)/100)},R=await i.workspace(e,C),v=await i.waitJob(R.data.id,f);if(f(v),v.state!=="succeeded"){m(v.error?.message??v.state);return}const A=$g(v);if(t.current?.setWorkspace(A),g(!0),v.plot_url){const B=await fetch(v.plot_url,{headers:i.headers()});B.ok&&M(URL.createObjectURL(await B.blob()))}}catch(C){m(C.message)}},b=d?.report;return T("div",{class:"overlay br",style:{maxWidth:"320px"},children:s?T("div",{children:[T("div",{class:"row",children:[T("b",{children:"Workspace map"}),T("span",{class:"spacer"}),T("button",{class:"small",onClick:()=>o(!1),children:"×"})]}),T("div",{class:"muted",children:["at α β γ = ",n.map(C=>C.toFixed(1)).join(", "),"° (the selected keyframe's), margin ",r," N"]}),T("div",{class:"row",children:[T("label",{children:["grid ",T("input",{type:"text","aria-label":"workspace grid",style:{width:"44px"},value:a,onInput:C=>c(C.target.value)})]}),T("label",{children:["|a| ≤ ",T("input",{type:"text","aria-label":"workspace acceleration",style:{width:"44px"},value:l,onInput:C=>h(C.target.value)})," m/s²"]}),T("button",{class:"small primary",onClick:S,disabled:!!d&&(d.state==="queued"||d.state==="running"),children:"Map"})]}),d&&(d.state==="queued"||d.state==="running")&&T("div",{children:[T("progress",{max:1,value:d.progress})," ",T("span",{class:"mono",children:d.stage})]}),d?.state==="succeeded"&&b&&T("div",{children:[T("div",{children:[b.volume_m3?.toFixed(2)," m³ feasible (",((b.feasible_fraction??0)*100).toFixed(0)," % of the box)",b.feasible_mask?"":" · extent only (no cell mask in this job)"]}),T("label",{children:[T("input",{type:"checkbox",checked:E,onChange:C=>{const R=C.target.checked;g(R),t.current?.setWorkspace(R?$g(d):null)}})," show in 3-D"]}),_&&T(lr,{children:[" · ",T("a",{href:_,target:"_blank",rel:"noreferrer",children:"slices (PNG)"})]})]}),p&&T("div",{class:"bad",children:p})]}):T("button",{class:"small",onClick:()=>o(!0),children:"Workspace…"})})}function SR({store:i,rigs:e}){const t=i.doc,n=t.planning??{},r=i.clientErrors.concat(i.serverErrors),s=c=>r.some(l=>l.loc===c||l.loc.startsWith(c+".")),o=c=>c.trim()===""?void 0:Number(c),a=(c,l)=>i.edit(h=>{const d={...h.planning??{}};l===void 0||l===""||Number.isNaN(l)?delete d[c]:d[c]=l,h.planning=d,Object.keys(d).length||delete h.planning},`planning:${c}`);return T("div",{class:"settings scroll",children:[T("label",{children:["Name",T("input",{type:"text","aria-label":"name",class:s("name")?"invalid":"",value:t.name,onInput:c=>i.edit(l=>{l.name=c.target.value},"name")})]}),T("label",{children:["Description",T("input",{type:"text","aria-label":"description",value:t.description??"",onInput:c=>i.edit(l=>{const h=c.target.value;h?l.description=h:delete l.description},"description")})]}),T("label",{children:["Rig",T("select",{"aria-label":"rig",value:t.rig??"williams2007",onChange:c=>i.edit(l=>{l.rig=c.target.value}),children:[e.map(c=>T("option",{value:c.builtin?c.name:c.id,children:[c.name,c.builtin?" (built-in)":""]},c.id)),!e.some(c=>c.name===t.rig||c.id===t.rig)&&T("option",{value:t.rig,children:t.rig})]})]}),T("label",{children:["Output rate [Hz]",T("input",{type:"text","aria-label":"output_rate_hz",class:s("output_rate_hz")?"invalid":"",value:String(t.output_rate_hz??1e3),onInput:c=>{const l=o(c.target.value);l!==void 0&&Number.isFinite(l)&&i.edit(h=>{h.output_rate_hz=l},"rate")}})]}),T("label",{children:["From home",T("input",{type:"checkbox","aria-label":"transitions.from_home",checked:!!t.transitions?.from_home,onChange:c=>i.edit(l=>{l.transitions={...l.transitions??{},from_home:c.target.checked}})})]}),T("label",{children:["To home",T("input",{type:"checkbox","aria-label":"transitions.to_home",checked:!!t.transitions?.to_home,onChange:c=>i.edit(l=>{l.transitions={...l.transitions??{},to_home:c.target.checked}})})]}),T("h3",{style:{marginTop:"12px"},children:"Planning"}),T("label",{children:["Tension margin [N]",T("input",{type:"text","aria-label":"planning.tension_margin_N",class:s("planning.tension_margin_N")?"invalid":"",placeholder:"5",value:n.tension_margin_N===void 0?"":String(n.tension_margin_N),onInput:c=>a("tension_margin_N",o(c.target.value))})]}),T("label",{children:["Limit fraction",T("input",{type:"text","aria-label":"planning.limit_fraction",class:s("planning.limit_fraction")?"invalid":"",placeholder:"0.99",value:n.limit_fraction===void 0?"":String(n.limit_fraction),onInput:c=>a("limit_fraction",o(c.target.value))})]}),T("label",{children:["Jerk fraction",T("input",{type:"text","aria-label":"planning.jerk_fraction",class:s("planning.jerk_fraction")?"invalid":"",placeholder:"0.97",value:n.jerk_fraction===void 0?"":String(n.jerk_fraction),onInput:c=>a("jerk_fraction",o(c.target.value))})]}),T("label",{children:["Stretch infeasible",T("input",{type:"checkbox","aria-label":"planning.stretch_infeasible",checked:!!n.stretch_infeasible,onChange:c=>a("stretch_infeasible",c.target.checked||void 0)})]}),r.filter(c=>!c.loc.startsWith("keyframes")).map(c=>T("div",{class:"bad",role:"alert",children:[c.loc,": ",c.msg]},c.loc+c.msg)),T("p",{class:"muted",children:"Limits and safety overrides: edit them in the Source tab (same keys as the rig file; a ride may only tighten safety)."})]})}function MR({store:i}){const[e,t]=xt("yaml"),[n,r]=xt(()=>Wl(i.doc,"yaml")),[s,o]=xt(null),a=oi(On(i.doc)),c=oi(!1);gn(()=>{const f=On(i.doc);f!==a.current&&!c.current&&(a.current=f,r(Wl(i.doc,e)),o(null))});const l=f=>{t(f),a.current=On(i.doc),r(Wl(i.doc,f)),o(null)},h=f=>{r(f);try{const p=lc(f,e);o(null),a.current=On(p),i.replaceDoc(p,"source")}catch(p){o({msg:p.message,line:p instanceof Ma?p.line:null})}},d=i.clientErrors;return T("div",{style:{display:"flex",flexDirection:"column",flex:1,minHeight:0},children:[T("div",{class:"row",style:{marginBottom:"6px"},children:[T("span",{class:"muted",children:"Format"}),T("button",{class:`small ${e==="yaml"?"primary":""}`,onClick:()=>l("yaml"),children:"YAML"}),T("button",{class:`small ${e==="json"?"primary":""}`,onClick:()=>l("json"),children:"JSON"}),T("span",{class:"spacer"}),T("span",{class:"muted",children:"edits apply as soon as the text parses"})]}),T("textarea",{class:`source ${s?"invalid":""}`,"aria-label":"Ride source",spellcheck:!1,value:n,onFocus:()=>{c.current=!0},onBlur:()=>{c.current=!1,i.history.seal()},onInput:f=>h(f.target.value)}),s&&T("div",{class:"bad",role:"alert",children:[s.line?`line ${s.line}: `:"",s.msg]}),!s&&d.length>0&&T("div",{class:"bad",role:"alert",children:d.slice(0,5).map(f=>T("div",{children:[f.loc,": ",f.msg]},f.loc+f.msg))})]})}const Zg={authored:"var(--authored)",planned:"var(--planned)",ptp:"var(--ptp)",hold:"var(--hold)",motion:"var(--motion)"},_h={authored:"authored",planned:"planned (jerk-limited)",ptp:"PTP",hold:"hold",motion:"canned motion"},Kg=78,ea=8,vh=8,ds=36,ps=12,so=22;function bR(i){const e=i/10,n=[.1,.2,.5,1,2,5,10,15,30,60,120,300].find(s=>s>=e)??600,r=[];for(let s=0;s<=i+1e-9;s+=n)r.push(Math.round(s*1e3)/1e3);return r}function ER({store:i,playback:e,data:t,hasTrack:n}){const r=oi(null),s=oi(null),[o,a]=xt(800),[c,l]=xt(null),h=Math.max(t.duration,e.duration,1)*1.02,d=S=>ea+S/h*(o-ea-vh),f=S=>Math.max(0,(S-ea)/(o-ea-vh)*h);gn(()=>{const S=r.current,b=new ResizeObserver(()=>a(S.clientWidth||800));return b.observe(S),()=>b.disconnect()},[]),gn(()=>e.onTick(S=>{const b=s.current;if(b){const C=d(S);b.setAttribute("x1",String(C)),b.setAttribute("x2",String(C))}}),[e,o,h]);const p=S=>{const b=r.current.getBoundingClientRect();return S.clientX-b.left},m=(S,b)=>{S.stopPropagation(),i.select(b.index),b.timed&&(S.currentTarget.setPointerCapture(S.pointerId),l({index:b.index,t:b.time}))},E=S=>{if(!c)return;const b=Math.round(f(p(S))*100)/100;l({...c,t:b}),i.edit(C=>{const R=C.keyframes[c.index];R.t=b},`timeline:${c.index}`)},g=()=>{c&&(l(null),i.history.seal())},_=i.selected,M=d(e.time);return T("div",{class:"timeline",children:[T("svg",{ref:r,height:Kg,role:"img","aria-label":"Timeline","data-planned":String(t.planned),onPointerDown:S=>{n&&e.seek(f(p(S)))},onPointerMove:S=>E(S),onPointerUp:g,onPointerCancel:g,children:[bR(h).map(S=>T("g",{children:[T("line",{x1:d(S),x2:d(S),y1:ds+ps+2,y2:ds+ps+7,stroke:"#9aa4b2"}),T("text",{x:d(S),y:Kg-6,"font-size":"10","text-anchor":"middle",fill:"#5d6878",children:[S,"s"]})]},S)),T("line",{x1:ea,x2:o-vh,y1:ds+ps/2,y2:ds+ps/2,stroke:"#e1e5ea","stroke-width":"2"}),t.segments.map((S,b)=>T("rect",{class:`seg seg-${S.cls}`,x:d(S.start),y:S.cls==="hold"?ds+2:ds,width:Math.max(1.5,d(S.end)-d(S.start)),height:S.cls==="hold"?ps-4:ps,rx:"2",fill:Zg[S.cls],opacity:t.planned?.9:.45,children:T("title",{children:`${_h[S.cls]}${S.segment!==null?` · segment ${S.segment}`:""} · keyframes ${S.keyframes.join(", ")} · ${S.start.toFixed(2)}–${S.end.toFixed(2)} s`})},`s${b}`)),t.items.map(S=>{const b=c&&c.index===S.index?c.t:S.time,C=d(b),R=_===S.index?7:5;return T("g",{class:`marker ${S.timed?"timed":""}`,"data-index":S.index,"data-time":b.toFixed(3),onPointerDown:v=>m(v,S),children:[T("rect",{x:C-8,y:so-10,width:"16",height:"20",fill:"transparent"}),T("path",{d:`M ${C} ${so-R} L ${C+R} ${so} L ${C} ${so+R} L ${C-R} ${so} Z`,fill:S.estimated?"#fff":_===S.index?"#e08a00":"#1f6feb",stroke:_===S.index?"#b35900":"#1f6feb","stroke-width":"1.5","stroke-dasharray":S.estimated?"2 2":void 0}),T("text",{x:C,y:so-10,"font-size":"9","text-anchor":"middle",fill:"#5d6878",children:S.index}),T("title",{children:`keyframe ${S.index} at ${b.toFixed(2)} s${S.timed?" (authored t: drag to retime)":S.estimated?" (estimated: compile for the planned time)":" (planned)"}`})]},`k${S.index}`)}),T("line",{ref:s,x1:M,x2:M,y1:4,y2:ds+ps+4,stroke:"#d9342b","stroke-width":"1.5",visibility:n?"visible":"hidden"})]}),T("div",{class:"row muted",style:{fontSize:"11px"},children:[Object.keys(_h).map(S=>T("span",{children:[T("span",{class:"swatch",style:{background:Zg[S]}}),_h[S]]},S)),T("span",{class:"spacer"}),T("span",{children:t.planned?"planned times of the compiled track":"estimated times (compile for the planned ones)"})]})]})}let ha=[],wR=1;const Mc=new Set;function es(i,e=3500){const t=wR++;ha=[...ha,{id:t,text:i}],Mc.forEach(n=>n()),setTimeout(()=>{ha=ha.filter(n=>n.id!==t),Mc.forEach(n=>n())},e)}function Jg(){const[,i]=xt(0);return gn(()=>{const e=()=>i(t=>t+1);return Mc.add(e),()=>{Mc.delete(e)}},[]),T("div",{class:"toasts","aria-live":"polite",children:ha.map(e=>T("div",{class:"toast",children:e.text},e.id))})}function AR({api:i,id:e,schema:t}){const n=Zr(()=>new mx(i,e,t),[i,e,t]),r=Zr(()=>new _x,[n]),s=Zr(()=>new m0(i),[i]),o=Zr(()=>new vx(i),[i]);na(n),na(r),na(s),na(o);const[a,c]=xt("table"),[l,h]=xt([]),[d,f]=xt(""),p=oi(null),m=oi(null),E=oi(null),g=oi(null),_=oi(null),M=oi(!1);gn(()=>(n.load().catch(K=>f(K.message)),i.listRigs().then(K=>h(K.data)).catch(()=>{}),window.__vss={store:n,playback:r,probe:s,plots:()=>E.current,scene:()=>p.current},()=>{r.pause(),n.dispose()}),[n]);const S=n.doc,b=S.rig??"williams2007",C=Number(S.planning?.tension_margin_N??5),R=n.selected,v=R!==null?S.keyframes[R]:void 0,A=v?tn(v)?oc(S.keyframes,R-1):v.pose:null,B=A?A.join(","):"";gn(()=>{s.request(b,A&&A.every(Number.isFinite)?A:null,C)},[B,b,C]);const D=n.track;gn(()=>{if(!D||!m.current)return;const K=performance.now();E.current?.destroy();const se=E.current=new RS(m.current);se.onSeek=me=>r.seek(me),se.onHover=me=>{r.playing||W(D,me??r.time)},se.set(TR(D),D.track.t[D.track.n-1]??0),r.setDuration(D.track.t[D.track.n-1]??0);const de=D.track,he=Math.max(1,Math.ceil(de.n/3e3)),ae=Math.ceil(de.n/he),_e=new Float32Array(ae*3);for(let me=0;me<ae;me++){const Me=Math.min(de.n-1,me*he);_e[3*me]=de.pos[0][Me],_e[3*me+1]=de.pos[1][Me],_e[3*me+2]=de.pos[2][Me]}O.current=_e,r.seek(Math.min(r.time,r.duration)),D.timings.ready_ms+=performance.now()-K,window.__vss={...window.__vss??{},plotsReadyAt:performance.now(),plotsMs:performance.now()-K};const xe=()=>se.resize();return addEventListener("resize",xe),()=>removeEventListener("resize",xe)},[D]);const O=oi(null);gn(()=>{const K=S.keyframes.filter(de=>!tn(de)).map(de=>de.pose),se=R!==null&&v&&!tn(v)?S.keyframes.slice(0,R).filter(de=>!tn(de)).length:null;p.current?.setPath(D?O.current:null,K,se)});const W=(K,se)=>{const de=p.current;if(!de)return;const he=K.track,ae=Ah(he,se),_e=new Array(he.nCables);for(let me=0;me<he.nCables;me++)_e[me]=he.tension[me][ae];const xe=K.limits;de.setTrackPose([he.pos[0][ae],he.pos[1][ae],he.pos[2][ae]],[he.quat[0][ae],he.quat[1][ae],he.quat[2][ae],he.quat[3][ae]],_e,xe.tension_min_N??0,xe.tension_max_N??1,!0)};gn(()=>r.onTick(K=>{n.track&&(W(n.track,K),E.current?.setTime(K)),g.current&&(g.current.textContent=`${K.toFixed(3)} / ${r.duration.toFixed(3)} s`),_.current&&document.activeElement!==_.current&&(_.current.value=String(K))}),[r,n]);const j=Zr(()=>{const K=n.plannedSegments;return K&&D?{...ep(S,K,(de,he,ae)=>{const _e=S.keyframes[de];return tn(_e)?null:wx(D.track,_e.pose,he,ae)}),planned:!0}:K?{...ep(S,K),planned:!0}:{...ax(S,n.rig?.homePose),planned:!1}},[n.version,D]);gn(()=>{const K=se=>{const de=se.ctrlKey||se.metaKey,he=se.key;if(de&&(he==="z"||he==="Z")&&!se.shiftKey){se.preventDefault(),n.undo();return}if(de&&((he==="z"||he==="Z")&&se.shiftKey||he==="y"||he==="Y")){se.preventDefault(),n.redo();return}if(de&&(he==="s"||he==="S")){se.preventDefault(),n.save().then(me=>me&&es("Saved"));return}if(de&&he==="Enter"){se.preventDefault(),n.compile();return}const ae=se.target;if(ae&&(ae.tagName==="INPUT"||ae.tagName==="TEXTAREA"||ae.tagName==="SELECT"||ae.isContentEditable)||de)return;const _e=n.doc.keyframes.length,xe=n.selected;if(he===" ")se.preventDefault(),r.toggle();else if(he==="ArrowLeft"||he==="ArrowRight")se.preventDefault(),r.seek(r.time+(he==="ArrowLeft"?-1:1)*(se.shiftKey?1:.1));else if(he==="Home")se.preventDefault(),r.seek(0);else if(he==="End")se.preventDefault(),r.seek(r.duration);else if(se.altKey&&(he==="ArrowUp"||he==="ArrowDown")&&xe!==null){se.preventDefault();const me=xe+(he==="ArrowUp"?-1:1);me>=0&&me<_e&&(n.edit(Me=>{const[ze]=Me.keyframes.splice(xe,1);Me.keyframes.splice(me,0,ze)}),n.select(me))}else if(he==="ArrowUp"||he==="k"||he==="K")se.preventDefault(),n.select(xe===null?0:Math.max(0,xe-1));else if(he==="ArrowDown"||he==="j"||he==="J")se.preventDefault(),n.select(xe===null?0:Math.min(_e-1,xe+1));else if((he==="Delete"||he==="Backspace")&&xe!==null&&_e>1)se.preventDefault(),n.edit(me=>{me.keyframes.splice(xe,1)}),n.select(Math.min(xe,_e-2));else if((he==="Insert"||he==="n"||he==="N")&&_e>0){se.preventDefault();const me=xe??_e-1;n.edit(Me=>{const ze=oc(Me.keyframes,me);Me.keyframes.splice(me+1,0,{pose:[Math.round((ze[0]+.1)*1e4)/1e4,ze[1],ze[2],ze[3],ze[4],ze[5]]})}),n.select(me+1)}};return addEventListener("keydown",K),()=>removeEventListener("keydown",K)},[n,r]);const F=async()=>{const K=await Th(".yaml,.yml,.json");if(K)try{n.replaceDoc(lc(K.text)),es(`Imported ${K.name} (undo with Ctrl+Z; not saved yet)`)}catch(se){n.banner={kind:"error",text:`${K.name}: ${se instanceof Ma&&se.line?`line ${se.line}: `:""}${se.message}`},n.emit()}},Y=K=>Tx(`${S.name||"ride"}.${K}`,Wl(S,K),K==="json"?"application/json":"application/yaml"),ie=K=>{const se=n.selected;se===null||tn(n.doc.keyframes[se])||n.edit(de=>{de.keyframes[se].pose=K},`gizmo:${se}`)};if(d)return T("div",{class:"card",children:[T("div",{class:"banner error",role:"alert",children:["Could not open the ride: ",d]}),T("a",{href:"#/",children:"Back to the library"})]});const $=n.compileState,re=$.phase==="saving"||$.phase==="queued"||$.phase==="running",ne=n.clientErrors.length;return T("div",{class:"editor",children:[T("div",{class:"toolbar",children:[T("button",{class:"small",onClick:()=>ec("#/"),children:"← Library"}),T("span",{class:"name","data-testid":"ride-name",children:S.name||"…"}),T("span",{class:"muted",children:["revision ",n.revision||"…"]}),n.dirty&&T("span",{class:"dirty","data-testid":"dirty",children:"● unsaved changes (kept as a draft in this browser)"}),ne>0&&T("span",{class:"bad",children:[ne," error",ne>1?"s":""]}),T("span",{class:"spacer"}),T("button",{onClick:()=>n.undo(),disabled:!n.history.canUndo,title:"Undo (Ctrl+Z)",children:"Undo"}),T("button",{onClick:()=>n.redo(),disabled:!n.history.canRedo,title:"Redo (Ctrl+Shift+Z)",children:"Redo"}),T("button",{onClick:F,title:"Replace the document with a ride file (undoable)",children:"Import…"}),T("button",{onClick:()=>Y("yaml"),children:"Export YAML"}),T("button",{onClick:()=>Y("json"),children:"Export JSON"}),T("button",{onClick:()=>{n.save().then(K=>K&&es("Saved"))},disabled:n.saving||!n.dirty&&!n.conflict,title:"Save (Ctrl+S)",children:n.saving?"Saving…":"Save"}),T("button",{class:"primary",onClick:()=>{n.compile()},disabled:re,title:"Save if needed, then compile (Ctrl+Enter)",children:"Compile"}),T("div",{style:{flexBasis:"100%",height:0}}),T("div",{style:{flex:1},children:[n.conflict&&T("div",{class:"banner conflict",role:"alert","data-testid":"conflict",children:[T("span",{children:n.conflict.message}),T("span",{class:"spacer"}),T("button",{class:"small primary",onClick:()=>{n.reload()},children:"Reload (discard my changes)"}),T("button",{class:"small",onClick:()=>{n.conflict=null,n.emit()},children:"Keep editing"})]}),n.draft&&T("div",{class:"banner info","data-testid":"draft",children:[T("span",{children:["An unsaved draft of this ride from ",new Date(n.draft.savedAt).toLocaleString()," is kept in this browser",n.draft.baseRevision!==n.revision?` (it was based on revision ${n.draft.baseRevision}; the ride is now at ${n.revision})`:"","."]}),T("span",{class:"spacer"}),T("button",{class:"small primary",onClick:()=>n.restoreDraft(),children:"Restore draft"}),T("button",{class:"small",onClick:()=>n.discardDraft(),children:"Discard"})]}),n.banner&&T("div",{class:`banner ${n.banner.kind}`,role:n.banner.kind==="error"?"alert":"status","data-testid":"banner",children:[T("span",{children:n.banner.text}),T("span",{class:"spacer"}),T("button",{class:"small",onClick:()=>{n.banner=null,n.emit()},children:"×"})]}),n.rigError&&T("div",{class:"banner error",children:n.rigError})]})]}),T("div",{class:"left",children:T("div",{class:"card",children:[T("div",{class:"tabs",role:"tablist",children:[T("button",{role:"tab",class:a==="table"?"active":"",onClick:()=>c("table"),children:"Keyframes"}),T("button",{role:"tab",class:a==="source"?"active":"",onClick:()=>c("source"),children:"Source"}),T("button",{role:"tab",class:a==="settings"?"active":"",onClick:()=>c("settings"),children:"Ride settings"})]}),a==="table"&&T(Px,{store:n,feas:o,margin:C}),a==="source"&&T(MR,{store:n}),a==="settings"&&T(SR,{store:n,rigs:l})]})}),T("div",{class:"view3d",children:T(wv,{api:i,rig:n.rig,rigRef:b,defaultMargin:C,ghost:{pose:A,editable:!!v&&!tn(v),statics:s.result,pending:s.pending,label:R===null?"":v&&tn(v)?`Motion ${R}: starts here`:`Keyframe ${R}`},onScene:K=>{p.current=K,K&&n.track&&W(n.track,r.time)},onGhostMove:ie,onGhostDrag:K=>{M.current=K,K||n.history.seal()},trackInfo:D?T("div",{class:"muted",children:["track r",D.revision," at the playhead · ghost: selected keyframe"]}):T("div",{class:"muted",children:"compile to play the track"})})}),T("section",{class:"card timeline-card","aria-label":"Timeline and playback",children:[T(ER,{store:n,playback:r,data:j,hasTrack:!!D}),T("div",{class:"transport",children:[T("button",{class:"small",onClick:()=>r.toggle(),disabled:!D,"aria-label":r.playing?"Pause":"Play",title:"Play / pause (Space)",children:r.playing?"❚❚ Pause":"▶ Play"}),T("input",{ref:_,type:"range","aria-label":"Scrub",min:0,max:r.duration||1,step:.001,disabled:!D,onInput:K=>r.seek(Number(K.target.value))}),T("span",{ref:g,class:"mono","data-testid":"time",children:[r.time.toFixed(3)," / ",r.duration.toFixed(3)," s"]}),T("select",{"aria-label":"Playback speed",value:String(r.speed),onChange:K=>{r.speed=Number(K.target.value),r.emit()},children:[.1,.25,.5,1,2,4].map(K=>T("option",{value:String(K),children:[K,"×"]},K))})]})]}),T(Ax,{store:n}),T("section",{class:"card plots-card","aria-label":"Plots",children:[T("div",{class:"row",children:[T("h2",{style:{margin:0},children:"Plots"}),T("span",{class:"muted",children:"drag to zoom · double-click to reset · click to seek · min/max-decimated to the pixel width from the full-rate track"})]}),!D&&T("p",{class:"muted",children:n.trackLoading?"Loading the track…":"Compile to plot the cable lengths, speeds, tensions, rider G and MSDV."}),T("div",{class:"plots",ref:m,"data-testid":"plots"})]})]})}function TR(i){const e=i.track,t=i.limits,n=JSON.parse(e.meta.cable_names??"null")??Array.from({length:e.nCables},(l,h)=>`cable_${h+1}`),r="#cf222e",s=(l,h,d=r)=>typeof l=="number"?[{value:l,label:h,color:d}]:[],o=i.rig.doc.safety?.envelope??{},a=[];["x","y","z"].forEach((l,h)=>{const d=o[l];if(d)for(const f of["max","min"])for(const[p,m]of d[f])p===0&&a.push({value:m,label:`G${l} ${f==="max"?"≤":"≥"} ${m} g`,color:Pu[h],dash:[6,3]})});const c=i.rig.doc.safety?.msdv_max_m_s15;return[{id:"lengths",title:"Cable lengths",unit:"m",x:e.t,ys:e.length,names:n,colors:Cu,includeLimits:!1,limits:[...s(t.length_min_m,"length min"),...s(t.length_max_m,"length max")],note:`range ${t.length_min_m??"?"}–${t.length_max_m??"?"} m`},{id:"speeds",title:"Cable speeds",unit:"m/s",x:e.t,ys:e.speed,names:n,colors:Cu,includeLimits:!0,limits:typeof t.cable_speed_max_m_s=="number"?[{value:t.cable_speed_max_m_s,label:"speed limit",color:r},{value:-t.cable_speed_max_m_s,label:"speed limit",color:r}]:[]},{id:"tensions",title:"Cable tensions",unit:"N",x:e.t,ys:e.tension,names:n,colors:Cu,includeLimits:!0,limits:[...s(t.tension_min_N,"t_min"),...s(t.tension_max_N,"t_max")]},{id:"riderG",title:"Rider G (rider frame)",unit:"g",x:e.t,ys:i.riderG,names:["Gx","Gy","Gz"],colors:Pu,includeLimits:!0,limits:a},{id:"msdv",title:"Motion-sickness dose (ISO 2631-1, Wf)",unit:"m/s^1.5",x:i.msdvT,ys:i.msdv,names:["MSDV x","MSDV y","MSDV z"],colors:Pu,includeLimits:!1,limits:s(c,`limit ${c}`),note:typeof c=="number"?`limit ${c} per axis`:""}]}function RR({api:i,onAuthError:e}){const[t,n]=xt(null),[r,s]=xt([]),[o,a]=xt([]),[c,l]=xt(""),[h,d]=xt(""),[f,p]=xt(null),m=async()=>{l(""),d("");try{const[v,A]=await Promise.all([i.listRides(),i.listRigs()]);n(v),s(A.data)}catch(v){v instanceof Li&&v.status===401&&e(),l(v.message)}};gn(()=>{m(),fetch("/samples.json").then(v=>v.ok?v.json():[]).then(a).catch(()=>a([]))},[i]);const E=async v=>{try{const A=await i.createRide(v);ec(`#/ride/${A.data.id}`)}catch(A){const B=A;l(`Could not create the ride: ${B.detail??B.message}${B.errors?.length?` (${B.errors.map(D=>`${D.loc}: ${D.msg}`).join("; ")})`:""}`)}},g=async v=>{const A=await i.getRide(v.id);return Number(A.data.revision)!==v.revision?(d(`“${v.name}” was changed elsewhere (now revision ${A.data.revision}, the list shows ${v.revision}).`),null):{doc:A.data,etag:A.etag??""}},_=(v,A)=>{v instanceof Li&&(v.status===412||v.status===428)?d(`${A}: ${v.detail}`):l(`${A}: ${v.message}`)},M=async v=>{try{const A=await i.getRide(v.id),B=sc(A.data);B.name=`${B.name} (copy)`.slice(0,200),await i.createRide(B),es(`Duplicated “${v.name}”`),await m()}catch(A){_(A,"Duplicate failed")}},S=async(v,A)=>{try{const B=await g(v);if(!B)return;const D=sc(B.doc);D.name=A,await i.updateRide(v.id,D,B.etag),p(null),es(`Renamed to “${A}”`),await m()}catch(B){_(B,"Rename failed")}},b=async v=>{if(confirm(`Delete the ride “${v.name}”? Its revisions and compiled tracks stay in the service's store, but the ride leaves the library.`))try{const A=await g(v);if(!A)return;await i.deleteRide(v.id,A.etag),es(`Deleted “${v.name}”`),await m()}catch(A){_(A,"Delete failed")}},C=async()=>{const v=await Th(".yaml,.yml,.json");if(v)try{await E(lc(v.text))}catch(A){l(`${v.name}: ${A instanceof Ma&&A.line?`line ${A.line}: `:""}${A.message}`)}},R=async()=>{const v=await Th(".yaml,.yml,.json");if(v)try{const A=lc(v.text),B=await i.createRig(A);es(`Added rig “${B.data.name}”`),await m()}catch(A){const B=A;l(`${v.name}: ${B.message}${B.errors?.length?` (${B.errors.map(D=>`${D.loc}: ${D.msg}`).join("; ")})`:""}`)}};return T("div",{class:"library",children:[T("section",{class:"card",children:[T("div",{class:"row",children:[T("h2",{style:{margin:0},children:"Rides"}),T("span",{class:"spacer"}),T("button",{class:"primary",onClick:()=>E({...ai(hx),name:`untitled ${new Date().toISOString().slice(0,16).replace("T"," ")}`}),children:"New ride"}),T("select",{"aria-label":"New from sample",value:"",onChange:v=>{const A=o.find(B=>B.name===v.target.value);A&&E({...ai(A.doc),name:`${A.doc.name}`})},children:[T("option",{value:"",children:"New from sample…"}),o.map(v=>T("option",{value:v.name,title:v.description,children:v.name},v.name))]}),T("button",{onClick:C,children:"Import file…"})]}),c&&T("div",{class:"banner error",role:"alert",children:[c,T("span",{class:"spacer"}),T("button",{class:"small",onClick:()=>l(""),children:"×"})]}),h&&T("div",{class:"banner conflict",role:"alert",children:[h,T("span",{class:"spacer"}),T("button",{class:"small",onClick:m,children:"Reload"})]}),t===null?T("p",{class:"muted",children:"Loading…"}):t.length===0?T("p",{class:"muted",children:"No rides yet: create one, start from a sample, or import a ride file."}):T("table",{class:"list","aria-label":"Rides",children:[T("thead",{children:T("tr",{children:[T("th",{children:"Name"}),T("th",{children:"Rig"}),T("th",{children:"Keyframes"}),T("th",{children:"Revision"}),T("th",{children:"Updated"}),T("th",{})]})}),T("tbody",{children:t.map(v=>T("tr",{"data-ride":v.name,children:[T("td",{children:[f?.id===v.id?T("form",{class:"row",onSubmit:A=>{A.preventDefault(),S(v,f.name.trim())},children:[T("input",{type:"text","aria-label":"New name",value:f.name,autoFocus:!0,onInput:A=>p({id:v.id,name:A.target.value}),onKeyDown:A=>{A.key==="Escape"&&p(null)}}),T("button",{class:"small",type:"submit",children:"OK"})]}):T("a",{href:`#/ride/${v.id}`,children:v.name}),v.description?T("div",{class:"muted",style:{fontSize:"11px"},children:v.description}):null]}),T("td",{children:v.rig}),T("td",{children:v.keyframes?.length??""}),T("td",{children:v.revision}),T("td",{class:"muted",children:new Date(v.updated+(/[zZ+]/.test(v.updated.slice(-6))?"":"Z")).toLocaleString()}),T("td",{class:"row",style:{justifyContent:"flex-end"},children:[T("button",{class:"small",onClick:()=>ec(`#/ride/${v.id}`),children:"Open"}),T("button",{class:"small",onClick:()=>M(v),children:"Duplicate"}),T("button",{class:"small",onClick:()=>p({id:v.id,name:v.name}),children:"Rename"}),T("button",{class:"small danger",onClick:()=>b(v),children:"Delete"})]})]},v.id))})]})]}),T("section",{class:"card",children:[T("div",{class:"row",children:[T("h2",{style:{margin:0},children:"Rigs"}),T("span",{class:"spacer"}),T("button",{onClick:R,children:"Add rig file…"})]}),T("table",{class:"list","aria-label":"Rigs",children:[T("thead",{children:T("tr",{children:[T("th",{children:"Name"}),T("th",{children:"Cables"}),T("th",{})]})}),T("tbody",{children:r.map(v=>T("tr",{children:[T("td",{children:[T("a",{href:`#/rig/${v.id}`,children:v.name})," ",v.builtin&&T("span",{class:"muted",children:"(built-in)"})]}),T("td",{children:v.cables}),T("td",{children:T("button",{class:"small",onClick:()=>ec(`#/rig/${v.id}`),children:"3-D & workspace"})})]},v.id))})]})]})]})}function CR({api:i,id:e}){const[t,n]=xt(null),[r,s]=xt(""),[o,a]=xt(null),c=Zr(()=>new m0(i),[i]);if(na(c),gn(()=>{i.getRig(e).then(h=>{const d=new Mh(h.data);n(d),a([...d.homePose])}).catch(h=>s(h.message))},[e]),gn(()=>{o&&c.request(e,o,0)},[o?.join(","),e]),r)return T("div",{class:"banner error",role:"alert",children:["Rig ",e,": ",r]});const l=t?.doc;return T("div",{class:"editor",children:[T("div",{class:"toolbar",children:[T("a",{href:"#/",children:"← Library"}),T("span",{class:"name",children:l?.name??e}),T("span",{class:"muted",children:l?`${t.n} cables · ${l.mass_kg??"?"} kg · tension ${l.limits?.tension_min_N}–${l.limits?.tension_max_N} N · length ${l.limits?.length_min_m}–${l.limits?.length_max_m} m`:""}),T("span",{class:"spacer"}),o&&T("span",{class:"mono",children:["probe pose ",o.map(h=>h.toFixed(3)).join(", ")]}),t&&T("button",{class:"small",onClick:()=>a([...t.homePose]),children:"Home pose"})]}),T("div",{class:"left",children:T("div",{class:"card scroll",children:[T("h3",{children:l?.name}),T("p",{class:"muted",children:String(l?.description??"")}),T("p",{children:["Move the probe pose with the gizmo: the readout shows its cable lengths, the bounded tension distribution and the exact static tension margin. ",T("b",{children:"Workspace…"})," maps the wrench-feasible, interference-free positions at one orientation (a job on the service)."]}),l&&T("pre",{class:"report",children:JSON.stringify({limits:l.limits,home_pose:l.home_pose,safety:l.safety},null,1)})]})}),T("div",{class:"view3d",children:T(wv,{api:i,rig:t,rigRef:e,defaultMargin:5,onScene:()=>{},ghost:{pose:o,editable:!0,statics:c.result,pending:c.pending,label:"Probe pose"},onGhostMove:h=>a(h)})})]})}const PR=[["Space","play / pause the compiled track"],["← / →","step 0.1 s back / forward (Shift: 1 s)"],["Home / End","to the start / end of the track"],["Ctrl+Z","undo"],["Ctrl+Shift+Z, Ctrl+Y","redo"],["Ctrl+S","save (PUT with If-Match)"],["Ctrl+Enter","compile"],["↑ / ↓ (J / K)","select the previous / next keyframe"],["Insert, N","new keyframe after the selected one"],["Delete","delete the selected keyframe"],["Alt+↑ / Alt+↓","move the selected keyframe up / down"],["W / E","gizmo: move / rotate"],["F","frame the rig in the 3-D view"],["?","this list"],["Esc","close a dialog"]];function LR({onClose:i}){return T("div",{class:"dialog-back",onClick:i,children:T("div",{class:"dialog",role:"dialog","aria-label":"Keyboard shortcuts",onClick:e=>e.stopPropagation(),children:[T("h2",{children:"Keyboard shortcuts"}),T("table",{children:T("tbody",{children:PR.map(([e,t])=>T("tr",{children:[T("td",{children:T("kbd",{children:e})}),T("td",{children:t})]},e))})}),T("p",{class:"muted",children:"Keys act on the editor when the focus is not in a text field (Ctrl combinations always do)."}),T("button",{onClick:i,children:"Close"})]})})}function jg(i){const e=/^#\/(ride|rig)\/([^/?#]+)/.exec(i);return e?{page:e[1],id:decodeURIComponent(e[2])}:{page:"library"}}function ec(i){location.hash!==i&&(location.hash=i)}function DR(){const[i,e]=xt(()=>jg(location.hash));return gn(()=>{const t=()=>e(jg(location.hash));return addEventListener("hashchange",t),()=>removeEventListener("hashchange",t)},[]),i}function IR(){const[i,e]=xt(()=>Kc.get()),[t,n]=xt(null),[r,s]=xt(!1),o=DR(),a=Zr(()=>{if(!i)return null;const l=new d0(i);return l.onBusy=(h,d)=>es(`The service is busy: retrying in ${h.toFixed(0)} s (attempt ${d})`),l},[i]);if(gn(()=>{a&&a.schema("ride").then(l=>n(l.data)).catch(()=>n(null))},[a]),gn(()=>{const l=h=>{const d=h.target,f=d&&(d.tagName==="INPUT"||d.tagName==="TEXTAREA"||d.tagName==="SELECT"||d.isContentEditable);h.key==="?"&&!f?(h.preventDefault(),s(p=>!p)):h.key==="Escape"&&s(!1)};return addEventListener("keydown",l),()=>removeEventListener("keydown",l)},[]),!a)return T(lr,{children:[T(NR,{onKey:l=>{Kc.set(l),e(l)}}),T(Jg,{})]});const c=()=>{Kc.clear(),e(null)};return T(lr,{children:[T("header",{class:"top",children:[T("span",{class:"brand",children:"VSS ride planner"}),T("a",{href:"#/",children:"Library"}),T("span",{class:"spacer"}),T("button",{class:"small",onClick:()=>s(!0),title:"Keyboard shortcuts (?)",children:["Shortcuts ",T("kbd",{children:"?"})]}),T("button",{class:"small",onClick:c,children:"Sign out"})]}),T("main",{children:[o.page==="library"&&T(RR,{api:a,onAuthError:c}),o.page==="ride"&&T(AR,{api:a,id:o.id,schema:t},o.id),o.page==="rig"&&T(CR,{api:a,id:o.id},o.id)]}),r&&T(LR,{onClose:()=>s(!1)}),T(Jg,{})]})}function NR({onKey:i}){const[e,t]=xt(""),[n,r]=xt(""),[s,o]=xt(!1);return T("form",{class:"card signin",onSubmit:async c=>{c.preventDefault();const l=e.trim();if(!l){r("Enter the API key `vss serve` printed at its first start (or VSS_BOOTSTRAP_API_KEY).");return}o(!0),r("");try{await new d0(l).get("/v1/rides?limit=1",{retries:2}),i(l)}catch(h){r(h instanceof Li&&h.status===401?"This API key is not known to the service.":h.message)}finally{o(!1)}},children:[T("h2",{children:"VSS ride planner"}),T("p",{class:"muted",children:"Sign in with an API key. It is kept for this browser tab only."}),T("label",{for:"api-key",children:"API key"}),T("input",{id:"api-key",type:"password",autoComplete:"off",value:e,onInput:c=>t(c.target.value),placeholder:"vss_…",autoFocus:!0}),n&&T("p",{class:"bad",role:"alert",children:n}),T("p",{children:T("button",{class:"primary",type:"submit",disabled:s,children:"Sign in"})})]})}Xv(T(IR,{}),document.getElementById("app"));requestAnimationFrame(()=>{window.__vssFirstPaint=performance.now()});
