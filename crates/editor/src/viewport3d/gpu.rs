//! The wgpu pipeline of the 3D view, run from an `egui_wgpu` paint
//! callback: the scene is drawn with 4× multisampling and a depth buffer
//! into an offscreen target the size of the view (`prepare`), then copied
//! into egui's frame by a full-screen triangle (`paint`). Lines, points and
//! triangles each have their own pipeline; surfaces add triangles.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};
use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, RenderState, ScreenDescriptor};
use eframe::wgpu;
use wgpu::util::DeviceExt as _;

use super::geometry::{Dot, Geometry, MeshVertex, Segment};

const SAMPLES: u32 = 4;
const COLOR: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const DEPTH: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
struct Uniforms {
    view_proj: [[f32; 4]; 4],
    viewport: [f32; 4],
    light: [f32; 4],
    eye: [f32; 4],
}

/// The offscreen targets for one view size.
struct Targets {
    size: [u32; 2],
    msaa: wgpu::TextureView,
    resolve: wgpu::TextureView,
    depth: wgpu::TextureView,
    blit: wgpu::BindGroup,
}

/// An instance or vertex buffer that grows as needed.
struct Growing {
    buffer: wgpu::Buffer,
    capacity: u64,
    usage: wgpu::BufferUsages,
    label: &'static str,
}

impl Growing {
    fn new(device: &wgpu::Device, label: &'static str) -> Self {
        let usage = wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST;
        Growing {
            buffer: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(label),
                size: 4096,
                usage,
                mapped_at_creation: false,
            }),
            capacity: 4096,
            usage,
            label,
        }
    }

    fn upload(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: &[u8]) {
        let need = data.len() as u64;
        if need > self.capacity {
            self.capacity = need.next_power_of_two();
            self.buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size: self.capacity,
                usage: self.usage,
                mapped_at_creation: false,
            });
        }
        if need > 0 {
            queue.write_buffer(&self.buffer, 0, data);
        }
    }
}

/// The GPU state of the 3D view, kept in egui_wgpu's callback resources.
pub struct Gpu {
    lines: wgpu::RenderPipeline,
    dots: wgpu::RenderPipeline,
    mesh: wgpu::RenderPipeline,
    blit: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    uniform_group: wgpu::BindGroup,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    segment_buf: Growing,
    dot_buf: Growing,
    mesh_buf: Growing,
    targets: Option<Targets>,
    counts: [u32; 3],
}

fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    (vs, fs): (&str, &str),
    buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(vs),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(vs),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers,
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: SAMPLES,
            mask: !0,
            alpha_to_coverage_enabled: false,
        },
        fragment: Some(wgpu::FragmentState {
            module,
            entry_point: Some(fs),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: COLOR,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl Gpu {
    /// Creates the pipelines for egui's frame format `target`.
    pub fn new(device: &wgpu::Device, target: wgpu::TextureFormat) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("casteljau 3D view"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shader.wgsl").into()),
        });
        let uniform_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("3D uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let uniforms = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("3D uniforms"),
            contents: bytemuck::bytes_of(&Uniforms::zeroed()),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let uniform_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("3D uniforms"),
            layout: &uniform_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("3D scene"),
            bind_group_layouts: &[Some(&uniform_layout)],
            immediate_size: 0,
        });
        let f4 = std::mem::size_of::<[f32; 4]>() as u64;
        let lines = pipeline(
            device,
            &scene_layout,
            &module,
            ("line_vs", "color_fs"),
            &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Segment>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4],
            })],
        );
        let dots = pipeline(
            device,
            &scene_layout,
            &module,
            ("dot_vs", "dot_fs"),
            &[Some(wgpu::VertexBufferLayout {
                array_stride: std::mem::size_of::<Dot>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4],
            })],
        );
        let mesh = pipeline(
            device,
            &scene_layout,
            &module,
            ("mesh_vs", "mesh_fs"),
            &[Some(wgpu::VertexBufferLayout {
                array_stride: 3 * f4,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4],
            })],
        );
        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("3D blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::NonFiltering),
                    count: None,
                },
            ],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("3D blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("3D blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("blit_vs"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("blit_fs"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("3D blit"),
            ..Default::default()
        });
        Gpu {
            lines,
            dots,
            mesh,
            blit,
            uniforms,
            uniform_group,
            blit_layout,
            sampler,
            segment_buf: Growing::new(device, "3D segments"),
            dot_buf: Growing::new(device, "3D dots"),
            mesh_buf: Growing::new(device, "3D triangles"),
            targets: None,
            counts: [0; 3],
        }
    }

    /// Registers the pipeline with egui's renderer (once per render state).
    pub fn install(render_state: &RenderState) {
        let gpu = Gpu::new(&render_state.device, render_state.target_format);
        render_state.renderer.write().callback_resources.insert(gpu);
    }

    fn targets(&mut self, device: &wgpu::Device, size: [u32; 2]) -> &Targets {
        if self.targets.as_ref().map(|t| t.size) != Some(size) {
            let make = |format, samples, usage| {
                device
                    .create_texture(&wgpu::TextureDescriptor {
                        label: Some("3D target"),
                        size: wgpu::Extent3d {
                            width: size[0],
                            height: size[1],
                            depth_or_array_layers: 1,
                        },
                        mip_level_count: 1,
                        sample_count: samples,
                        dimension: wgpu::TextureDimension::D2,
                        format,
                        usage,
                        view_formats: &[],
                    })
                    .create_view(&wgpu::TextureViewDescriptor::default())
            };
            let attach = wgpu::TextureUsages::RENDER_ATTACHMENT;
            let msaa = make(COLOR, SAMPLES, attach);
            let resolve = make(COLOR, 1, attach | wgpu::TextureUsages::TEXTURE_BINDING);
            let depth = make(DEPTH, SAMPLES, attach);
            let blit = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("3D blit"),
                layout: &self.blit_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(&resolve),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&self.sampler),
                    },
                ],
            });
            self.targets = Some(Targets {
                size,
                msaa,
                resolve,
                depth,
                blit,
            });
        }
        self.targets.as_ref().expect("just created")
    }
}

/// One frame of the 3D view.
pub struct ViewCallback {
    /// What to draw.
    pub geometry: Arc<Geometry>,
    /// The camera matrix.
    pub view_proj: [[f32; 4]; 4],
    /// The view's size in pixels.
    pub size: [u32; 2],
    /// Background colour.
    pub clear: [f64; 4],
    /// Direction towards the light.
    pub light: [f32; 3],
    /// The camera's position (the zebra stripes reflect the view ray).
    pub eye: [f32; 3],
}

impl CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(gpu) = resources.get_mut::<Gpu>() else {
            return Vec::new();
        };
        if self.size[0] == 0 || self.size[1] == 0 {
            return Vec::new();
        }
        let u = Uniforms {
            view_proj: self.view_proj,
            viewport: [self.size[0] as f32, self.size[1] as f32, 0.0, 0.0],
            light: [self.light[0], self.light[1], self.light[2], 0.0],
            eye: [self.eye[0], self.eye[1], self.eye[2], 1.0],
        };
        queue.write_buffer(&gpu.uniforms, 0, bytemuck::bytes_of(&u));
        let g = &self.geometry;
        gpu.segment_buf
            .upload(device, queue, bytemuck::cast_slice(&g.segments));
        gpu.dot_buf
            .upload(device, queue, bytemuck::cast_slice(&g.dots));
        gpu.mesh_buf.upload(
            device,
            queue,
            bytemuck::cast_slice::<MeshVertex, u8>(&g.triangles),
        );
        gpu.counts = [
            g.segments.len() as u32,
            g.dots.len() as u32,
            g.triangles.len() as u32,
        ];
        gpu.targets(device, self.size);
        let Gpu {
            lines,
            dots,
            mesh,
            uniform_group,
            segment_buf,
            dot_buf,
            mesh_buf,
            targets,
            counts,
            ..
        } = gpu;
        let t = targets.as_ref().expect("created above");
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("3D view"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &t.msaa,
                resolve_target: Some(&t.resolve),
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color {
                        r: self.clear[0],
                        g: self.clear[1],
                        b: self.clear[2],
                        a: self.clear[3],
                    }),
                    store: wgpu::StoreOp::Discard,
                },
                depth_slice: None,
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &t.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            ..Default::default()
        });
        pass.set_bind_group(0, &*uniform_group, &[]);
        if counts[2] > 0 {
            pass.set_pipeline(mesh);
            pass.set_vertex_buffer(0, mesh_buf.buffer.slice(..));
            pass.draw(0..counts[2], 0..1);
        }
        if counts[0] > 0 {
            pass.set_pipeline(lines);
            pass.set_vertex_buffer(0, segment_buf.buffer.slice(..));
            pass.draw(0..6, 0..counts[0]);
        }
        if counts[1] > 0 {
            pass.set_pipeline(dots);
            pass.set_vertex_buffer(0, dot_buf.buffer.slice(..));
            pass.draw(0..6, 0..counts[1]);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(gpu) = resources.get::<Gpu>() else {
            return;
        };
        let Some(t) = gpu.targets.as_ref().filter(|t| t.size == self.size) else {
            return;
        };
        pass.set_pipeline(&gpu.blit);
        pass.set_bind_group(0, &t.blit, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// The paint callback for a view filling `rect`.
pub fn paint_callback(rect: egui::Rect, callback: ViewCallback) -> egui::PaintCallback {
    egui_wgpu::Callback::new_paint_callback(rect, callback)
}
