#!/usr/bin/python3
"""Makes the text graph that OpenCV DNN needs to run a TensorFlow Object Detection API SSD graph.

    make_ssd_pbtxt.py --input frozen_inference_graph.pb --output ssd.pbtxt [--num-classes 1] ...

cv2.dnn.readNetFromTensorflow(pb, pbtxt) takes the network's layout from the text graph and the
weights from the binary graph (constants are looked up by name). The exported graph's own
pre- and post-processing (a TensorArray loop that resizes, the anchor generator, the batched
non-maximum suppression) are TensorFlow control flow that OpenCV does not run, so this script
  1. dumps the binary graph as text without tensor contents (cv2.dnn.writeTextGraph, Debian's
     python3-opencv),
  2. keeps the feature extractor and the box predictors (convolutions, batch norms, activations),
     drops Identity nodes, constants (read from the binary graph) and the pre/post-processing,
     and feeds the input placeholder to the pixel normalisation (Preprocessor/mul, /sub) that the
     graph keeps, so the caller feeds raw 0-255 RGB pixels resized to the input size,
  3. adds OpenCV's SSD head: the predictions flattened and concatenated, one PriorBox layer per
     feature map with the anchors of the SSD anchor generator, a sigmoid on the class logits
     and a DetectionOutput layer (output [1, 1, N, 7]: image, class, score, x1, y1, x2, y2 in
     [0, 1] of the input),
  4. writes the nodes in topological order.
Defaults: the anchor generator of ssdlite_mobilenet_v2 (6 layers, scales 0.2-0.95, aspect ratios
1, 2, 0.5, 3, 0.333, the lowest layer with the reduced set of 3 boxes), 300x300, one class.
"""
import argparse
import math
import os
import sys
import tempfile

KEEP_OPS = {'Conv2D', 'BiasAdd', 'Add', 'AddV2', 'Relu', 'Relu6', 'Placeholder', 'FusedBatchNorm',
            'FusedBatchNormV3', 'DepthwiseConv2dNative', 'ConcatV2', 'Mul', 'MaxPool', 'AvgPool', 'Sub',
            'ResizeNearestNeighbor', 'Pad'}
DROP_PREFIXES = ('MultipleGridAnchorGenerator/', 'Concatenate/', 'Postprocessor/', 'Preprocessor/map')
DROP_ATTRS = {'T', 'Tshape', 'N', 'Tidx', 'Tdim', 'use_cudnn_on_gpu', 'Index', 'Tperm', 'is_training',
              'Tpaddings'}


class Node:
    def __init__(self, name, op, inputs=None, attrs=None):
        self.name, self.op = name, op
        self.inputs = list(inputs or [])
        self.attrs = dict(attrs or {})  # key -> text of the `value { ... }` body (lines)


def unquote(text):
    text = text.strip()
    if len(text) < 2 or text[0] != '"' or text[-1] != '"':
        raise ValueError('expected a quoted string, got %r' % text)
    return text[1:-1]


def parse_text_graph(path):
    """Nodes of a GraphDef in protobuf text format as writeTextGraph prints it (2-space indents)."""
    nodes, node, attr_key, attr_lines, depth, other = [], None, None, None, 0, 0
    with open(path) as f:
        for raw in f:
            line = raw.rstrip('\n')
            if other:  # a top-level block other than a node (library, versions): skipped
                other += line.count('{') - line.count('}')
                continue
            if node is None:
                if line == 'node {':
                    node = Node('', '')
                elif line.endswith('{') and not line.startswith(' '):
                    other = 1
                elif line.strip():
                    raise ValueError('%s: unexpected top-level line %r' % (path, line))
                continue
            if attr_lines is not None:  # inside `attr { ... }`
                depth += line.count('{') - line.count('}')
                if depth == 0:
                    node.attrs[attr_key] = attr_lines
                    attr_key, attr_lines = None, None
                elif line.startswith('    key: '):
                    attr_key = unquote(line[len('    key: '):])
                elif not (line == '    value {' and depth == 2) and not (line == '    }' and depth == 1):
                    attr_lines.append(line[6:])
                continue
            if line == '}':
                nodes.append(node)
                node = None
            elif line.startswith('  name: '):
                node.name = unquote(line[8:])
            elif line.startswith('  op: '):
                node.op = unquote(line[6:])
            elif line.startswith('  input: '):
                node.inputs.append(unquote(line[9:]))
            elif line == '  attr {':
                attr_lines, depth = [], 1
            elif line.startswith('  device: ') or not line.strip():
                pass
            else:
                raise ValueError('%s: unexpected line in node %r: %r' % (path, node.name, line))
    if node is not None:
        raise ValueError('%s: unterminated node %r' % (path, node.name))
    return nodes


def base(name):
    """Node name of an input reference (drops ':1' output indices and '^' control marks)."""
    return name.lstrip('^').split(':')[0]


def value_attr(value):
    """Attr body for a bool, int, float, string or list (a tensor of floats or int32s)."""
    if isinstance(value, bool):
        return ['b: ' + ('true' if value else 'false')]
    if isinstance(value, int):
        return ['i: %d' % value]
    if isinstance(value, float):
        return ['f: %r' % value]
    if isinstance(value, str):
        return ['s: "%s"' % value]
    floats = any(isinstance(v, float) for v in value)
    lines = ['tensor {', '  dtype: %s' % ('DT_FLOAT' if floats else 'DT_INT32'),
             '  tensor_shape {', '    dim {', '      size: %d' % len(value), '    }', '  }']
    lines += ['  %s: %r' % ('float_val' if floats else 'int_val', float(v) if floats else int(v)) for v in value]
    return lines + ['}']


def make_node(name, op, inputs=(), **attrs):
    return Node(name, op, inputs, {k: value_attr(v) for k, v in attrs.items()})


def anchors(layer, args):
    """Widths and heights in input pixels of the SSD anchor generator's boxes of one layer."""
    n = args.num_layers
    scales = [args.min_scale + (args.max_scale - args.min_scale) * i / (n - 1) for i in range(n)] + [1.0]
    if layer == 0 and not args.no_reduce_lowest:
        w = [0.1, args.min_scale * math.sqrt(2.0), args.min_scale * math.sqrt(0.5)]
        h = [0.1, args.min_scale / math.sqrt(2.0), args.min_scale / math.sqrt(0.5)]
    else:
        s = scales[layer]
        w = [s * math.sqrt(a) for a in args.aspect_ratios] + [math.sqrt(s * scales[layer + 1])]
        h = [s / math.sqrt(a) for a in args.aspect_ratios] + [math.sqrt(s * scales[layer + 1])]
    side = min(args.width, args.height)
    return [x * side for x in w], [x * side for x in h]


def prune(nodes, placeholder):
    """Drops Identity nodes, constants and the pre/post-processing; feeds the placeholder on."""
    identity = {n.name: base(n.inputs[0]) for n in nodes if n.op in ('Identity', 'IdentityN') and n.inputs}

    def resolve(name):
        seen = set()
        while name in identity and name not in seen:
            seen.add(name)
            name = identity[name]
        return name

    kept, dropped = [], set()
    for n in nodes:
        if n.op in ('Identity', 'IdentityN'):
            continue
        if n.op == 'Const':
            continue  # read from the binary graph by name
        if n.op not in KEEP_OPS or n.name.startswith(DROP_PREFIXES):
            dropped.add(n.name)
            continue
        kept.append(n)
    fed, kept_names = [], {n.name for n in kept}
    for n in kept:
        inputs = [resolve(base(i)) for i in n.inputs if not i.startswith('^')]
        lost = [k for k, i in enumerate(inputs) if i in dropped]
        if lost and n.op != 'Placeholder':
            if (len(lost) == 1 and inputs[lost[0]].startswith('Preprocessor/') and
                    not any(i in kept_names for i in inputs)):
                inputs[lost[0]] = placeholder  # the image entered here through the dropped resize loop
                fed.append(n.name)
            else:
                inputs = [i for i in inputs if i not in dropped]
        n.inputs = inputs
        for key in DROP_ATTRS & set(n.attrs):
            del n.attrs[key]
    if len(fed) != 1:
        raise SystemExit('make_ssd_pbtxt: expected one node fed by the input, found %s' % (fed or 'none'))
    return kept


def add_head(nodes, placeholder, args):
    names = {n.name for n in nodes}
    for i in range(args.num_layers):
        for label in ('ClassPredictor', 'BoxEncodingPredictor'):
            if 'BoxPredictor_%d/%s/BiasAdd' % (i, label) not in names:
                raise SystemExit('make_ssd_pbtxt: BoxPredictor_%d/%s/BiasAdd not in the graph: is it an SSD '
                                 'with --num-layers %d and a convolutional box predictor?' % (i, label, args.num_layers))
    for n in nodes:
        if n.op == 'Conv2D' and n.name.startswith('BoxPredictor_') and n.name.endswith('/BoxEncodingPredictor/Conv2D'):
            n.attrs['loc_pred_transposed'] = value_attr(True)
    head = [make_node('concat/axis_flatten', 'Const', value=[-1])]
    for label in ('ClassPredictor', 'BoxEncodingPredictor'):
        flat = []
        for i in range(args.num_layers):
            src = 'BoxPredictor_%d/%s/BiasAdd' % (i, label)
            head.append(make_node(src + '/Flatten', 'Flatten', [src]))
            flat.append(src + '/Flatten')
        head.append(make_node(label + '/concat', 'ConcatV2', flat + ['concat/axis_flatten']))
    priors = []
    for i in range(args.num_layers):
        w, h = anchors(i, args)
        head.append(make_node('PriorBox_%d' % i, 'PriorBox', ['BoxPredictor_%d/BoxEncodingPredictor/BiasAdd' % i,
                                                             placeholder],
                              flip=False, clip=False, width=w, height=h, variance=[0.1, 0.1, 0.2, 0.2]))
        priors.append('PriorBox_%d' % i)
    head.append(make_node('PriorBox/concat', 'ConcatV2', priors + ['concat/axis_flatten']))
    head.append(make_node('ClassPredictor/concat3d/shape', 'Const', value=[0, -1, args.num_classes + 1]))
    head.append(make_node('ClassPredictor/concat3d', 'Reshape', ['ClassPredictor/concat', 'ClassPredictor/concat3d/shape']))
    head.append(make_node('ClassPredictor/concat/sigmoid', 'Sigmoid', ['ClassPredictor/concat3d']))
    head.append(make_node('ClassPredictor/concat/sigmoid/Flatten', 'Flatten', ['ClassPredictor/concat/sigmoid']))
    head.append(make_node('detection_out', 'DetectionOutput',
                          ['BoxEncodingPredictor/concat', 'ClassPredictor/concat/sigmoid/Flatten', 'PriorBox/concat'],
                          num_classes=args.num_classes + 1, share_location=True, background_label_id=0,
                          nms_threshold=0.6, top_k=100, code_type='CENTER_SIZE', keep_top_k=100,
                          confidence_threshold=0.01))
    return nodes + head


def reachable_and_sorted(nodes, output):
    """The nodes `output` depends on, inputs before their consumers (constants of the binary graph
    are not nodes here and are skipped)."""
    by_name = {n.name: n for n in nodes}
    order, state = [], {}
    stack = [(output, False)]
    while stack:
        name, done = stack.pop()
        if done:
            state[name] = 2
            order.append(by_name[name])
            continue
        if state.get(name) or name not in by_name:
            continue
        state[name] = 1
        stack.append((name, True))
        for i in reversed(by_name[name].inputs):
            if i in by_name and not state.get(i):
                stack.append((i, False))
    return order


def write_text_graph(nodes, path):
    with open(path, 'w') as f:
        for n in nodes:
            f.write('node {\n  name: "%s"\n  op: "%s"\n' % (n.name, n.op))
            for i in n.inputs:
                f.write('  input: "%s"\n' % i)
            for key in sorted(n.attrs, key=str.lower):
                f.write('  attr {\n    key: "%s"\n    value {\n' % key)
                for line in n.attrs[key]:
                    f.write('      %s\n' % line)
                f.write('    }\n  }\n')
            f.write('}\n')


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    p.add_argument('--input', required=True, help='frozen TensorFlow graph (.pb)')
    p.add_argument('--output', required=True, help='text graph to write (.pbtxt)')
    p.add_argument('--num-classes', type=int, default=1, help='classes without the background (1)')
    p.add_argument('--num-layers', type=int, default=6)
    p.add_argument('--min-scale', type=float, default=0.2)
    p.add_argument('--max-scale', type=float, default=0.95)
    p.add_argument('--aspect-ratios', type=lambda s: [float(x) for x in s.split(',')], default=[1.0, 2.0, 0.5, 3.0, 0.3333])
    p.add_argument('--width', type=int, default=300)
    p.add_argument('--height', type=int, default=300)
    p.add_argument('--no-reduce-lowest', action='store_true', help='the lowest layer has the full anchor set')
    args = p.parse_args()
    if args.num_layers < 2 or args.num_classes < 1 or not (0 < args.min_scale < args.max_scale <= 1):
        p.error('need --num-layers >= 2, --num-classes >= 1 and 0 < --min-scale < --max-scale <= 1')
    try:
        import cv2
    except ImportError:
        sys.exit('make_ssd_pbtxt: needs OpenCV for Python (Debian: python3-opencv; scripts/install-deps installs it)')
    if not os.path.isfile(args.input):
        sys.exit('make_ssd_pbtxt: %s: no such file' % args.input)
    fd, raw = tempfile.mkstemp(suffix='.pbtxt')
    os.close(fd)
    try:
        cv2.dnn.writeTextGraph(args.input, raw)
        nodes = parse_text_graph(raw)
    finally:
        os.remove(raw)
    placeholders = [n.name for n in nodes if n.op == 'Placeholder']
    if len(placeholders) != 1:
        sys.exit('make_ssd_pbtxt: expected one input placeholder, found %s' % placeholders)
    nodes = add_head(prune(nodes, placeholders[0]), placeholders[0], args)
    nodes = reachable_and_sorted(nodes, 'detection_out')
    tmp = args.output + '.tmp'
    write_text_graph(nodes, tmp)
    os.replace(tmp, args.output)  # never leave a half-written graph behind


if __name__ == '__main__':
    main()
